// Verifies that the language-model backend reaches the masonry walls (issue 14) through the
// same schema as the built-in interpreter: canned replies asking for a running-bond wall with
// halves, an L-corner and a door opening under a lintel plan on examples/scenes/masonry_yard.json,
// and a reply asking for English bond where there are no closers is refused in words.
#include <gtest/gtest.h>

#include <algorithm>

#include "llm_test_util.hpp"
#include "mortar/llm/llm.hpp"

namespace mortar::llm {
namespace {

using nlohmann::json;

// Answers every request with the same reply.
class CannedTransport : public Transport {
 public:
  std::string reply;
  HttpReply post(const HttpRequest&) override { return testing::content(reply); }
};

ModelConfig config() {
  ModelConfig c;
  c.url = "http://127.0.0.1:9/v1";
  c.model = "fake";
  c.fallback = Fallback::kAsk;
  c.retry.sleep = [](double) {};
  return c;
}

struct Rig {
  std::shared_ptr<CannedTransport> t = std::make_shared<CannedTransport>();
  session::Session s;
  explicit Rig(const std::string& scene)
      : s(testing::load_scene(scene),
          std::make_shared<LlmInterpreter>(config(), std::make_shared<interpret::BuiltinInterpreter>(), t)) {}
};

int placed_with_prefix(const session::Session& s, const std::string& prefix) {
  const auto& p = s.plan().layout.placements;
  return static_cast<int>(std::count_if(p.begin(), p.end(), [&](const plan::Placement& q) { return q.object.rfind(prefix, 0) == 0; }));
}

TEST(MasonryLlm, RunningBondWithHalves) {
  Rig r("masonry_yard.json");
  r.t->reply = R"({"primitives":[{"op":"WALL","target":"Build_Table","object_type":"brick","layers":5,"per_layer":4,"bond":"running","joint_gap_m":0.01}]})";
  const auto& turn = r.s.say("running bond wall, 5 courses of 4, halves at the ends, on the build table");
  ASSERT_EQ(turn.status, session::Status::kOk) << turn.message;
  EXPECT_EQ(r.s.plan().layout.placements.size(), 22u);
  EXPECT_EQ(placed_with_prefix(r.s, "half_"), 4) << turn.message;
}

TEST(MasonryLlm, LCornerAndDoorOpening) {
  Rig r("masonry_yard.json");
  r.t->reply = R"({"primitives":[{"op":"WALL","target":"Build_Table","layers":4,"per_layer":4,"bond":"running","joint_gap_m":0.01,"corner":{"at":"left","return_per_layer":3}}]})";
  const auto& l = r.s.say("an L-shaped wall, 4 along and 3 in the return, 4 courses");
  ASSERT_EQ(l.status, session::Status::kOk) << l.message;
  EXPECT_EQ(r.s.plan().layout.placements.size(), 28u);
  Rig d("masonry_yard.json");
  d.t->reply = R"({"primitives":[{"op":"WALL","target":"Build_Table","layers":5,"per_layer":8,"bond":"running","joint_gap_m":0.01,"opening":{"width_m":0.9}}]})";
  const auto& door = d.s.say("5 courses of 8 with a 0.9 m door opening in the middle");
  ASSERT_EQ(door.status, session::Status::kOk) << door.message;
  EXPECT_EQ(placed_with_prefix(d.s, "lintel_"), 1);
  EXPECT_NE(door.message.find("0.90 m opening"), std::string::npos) << door.message;
}

TEST(MasonryLlm, NoLintelOrClosersIsRefusedInWords) {
  Rig r("brick_wall.json");
  r.t->reply = R"({"primitives":[{"op":"WALL","source":"Table_1","target":"Table_2","layers":3,"per_layer":3,"bond":"running","opening":{"width_m":0.3}}]})";
  const auto& turn = r.s.say("3 courses of 3 with a 0.3 m gap");
  EXPECT_EQ(turn.status, session::Status::kInfeasible);
  EXPECT_NE(turn.message.find("needs a lintel over it"), std::string::npos) << turn.message;
  EXPECT_TRUE(r.s.plan().layout.placements.empty());
  Rig e("brick_wall.json");
  e.t->reply = R"({"primitives":[{"op":"WALL","source":"Table_1","target":"Table_2","layers":2,"per_layer":2,"bond":"english"}]})";
  const auto& eng = e.s.say("2 courses of 2 in English bond");
  EXPECT_EQ(eng.status, session::Status::kInfeasible);
  EXPECT_NE(eng.message.find("queen closers"), std::string::npos) << eng.message;
}

}  // namespace
}  // namespace mortar::llm
