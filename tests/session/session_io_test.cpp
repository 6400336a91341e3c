// Session files: save → load → compare field by field (turns, plan, UNDO history, approval),
// atomic writes leave no temporary files, and a malformed file is rejected with every problem
// named by its field. Reference: the session replayed in memory.
#include "mortar/session/session_io.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/plan_json.hpp"
#include "../support/scenes.hpp"

namespace mortar::session {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kWall =
    R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])";
const char* kBack = R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "backward", "magnitude_m": 0.1}])";
const char* kFarLeft = R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "left", "magnitude_m": 2.0}])";
const char* kUndo = R"([{"op": "UNDO"}])";

scene::Scene brick_wall() { return mortar::testing::load_example("brick_wall.json"); }

class SessionIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_session_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

void expect_same_plan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.layout.placements.size(), b.layout.placements.size());
  for (std::size_t i = 0; i < a.layout.placements.size(); ++i) {
    EXPECT_EQ(a.layout.placements[i].object, b.layout.placements[i].object);
    EXPECT_TRUE(a.layout.placements[i].X_W_to.isApprox(b.layout.placements[i].X_W_to, 1e-12)) << i;
    EXPECT_TRUE(a.layout.placements[i].X_W_from.isApprox(b.layout.placements[i].X_W_from, 1e-12)) << i;
  }
  ASSERT_EQ(a.motions.size(), b.motions.size());
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    EXPECT_EQ(a.motions[i].step, b.motions[i].step);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(a.motions[i].joints[k], b.motions[i].joints[k], 1e-12);
  }
}

void expect_same(const Session& a, const Session& b) {
  ASSERT_EQ(a.turns().size(), b.turns().size());
  for (std::size_t i = 0; i < a.turns().size(); ++i) {
    const Turn& x = a.turns()[i];
    const Turn& y = b.turns()[i];
    EXPECT_EQ(x.number, y.number);
    EXPECT_EQ(x.said, y.said);
    EXPECT_EQ(x.status, y.status) << x.said;
    EXPECT_EQ(x.message, y.message);
    EXPECT_EQ(x.primitives, y.primitives);
    EXPECT_EQ(x.choices, y.choices);
    EXPECT_EQ(x.subject, y.subject);
    EXPECT_EQ(x.backend, y.backend);
  }
  EXPECT_EQ(a.undo_depth(), b.undo_depth());
  EXPECT_EQ(a.approved(), b.approved());
  expect_same_plan(a.plan(), b.plan());
  EXPECT_EQ(scene::scene_to_json(a.scene()), scene::scene_to_json(b.scene()));
}

TEST_F(SessionIo, RoundTripRebuildsTurnsPlanHistoryAndApproval) {
  Session s(brick_wall());
  ASSERT_EQ(s.apply(json::parse(kWall), "Pick bricks from Table 1 and stack them as a wall", "builtin").status,
            Status::kOk);
  ASSERT_EQ(s.apply(json::parse(kBack), "Move the wall 10cm backward", "builtin").status, Status::kOk);
  const Turn& far = s.apply(json::parse(kFarLeft), "move the wall 2 m to the left", "builtin");
  ASSERT_NE(far.status, Status::kOk);
  Turn question;
  question.said = "put the bricks on the table";
  question.status = Status::kNeedsClarification;
  question.message = "Which table: Table_1 or Table_2?";
  question.choices = {"Table_1", "Table_2"};
  question.backend = "llm";
  ASSERT_TRUE(s.restore_turn(question));
  ASSERT_TRUE(s.approve());

  ASSERT_TRUE(save_session_file(file("s.json"), s));
  Diagnostics d;
  auto back = load_session_file(file("s.json"), d);
  ASSERT_TRUE(back) << back.error().message();
  expect_same(s, *back);
  EXPECT_TRUE(back->approved());

  // The rebuilt history steps back exactly as the original does.
  const Turn& u1 = s.apply(json::parse(kUndo), "undo", "builtin");
  const Turn& u2 = back->apply(json::parse(kUndo), "undo", "builtin");
  EXPECT_EQ(u1.status, Status::kOk);
  EXPECT_EQ(u1.message, u2.message);
  expect_same(s, *back);
  EXPECT_FALSE(back->approved()) << "a change withdraws the approval";

  // And a second round trip of the session file gives the same document.
  ASSERT_TRUE(save_session_file(file("s2.json"), *back));
  Diagnostics d2;
  auto again = load_session_file(file("s2.json"), d2);
  ASSERT_TRUE(again);
  EXPECT_EQ(session_to_json(*again), session_to_json(*back));
}

TEST_F(SessionIo, EmptySessionRoundTrips) {
  Session s(brick_wall());
  ASSERT_TRUE(save_session_file(file("empty.json"), s));
  Diagnostics d;
  auto back = load_session_file(file("empty.json"), d);
  ASSERT_TRUE(back);
  expect_same(s, *back);
}

TEST_F(SessionIo, SaveReplacesAtomicallyAndLeavesNoTemporaryFile) {
  Session s(brick_wall());
  ASSERT_TRUE(save_session_file(file("s.json"), s));
  ASSERT_EQ(s.apply(json::parse(kWall), "wall", "builtin").status, Status::kOk);
  ASSERT_TRUE(save_session_file(file("s.json"), s));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) {
    ++files;
    EXPECT_EQ(e.path().filename(), "s.json");
  }
  EXPECT_EQ(files, 1);
  Diagnostics d;
  auto back = load_session_file(file("s.json"), d);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->turns().size(), 1u);
}

TEST_F(SessionIo, SaveIntoMissingDirectoryFailsWithASentence) {
  Session s(brick_wall());
  auto r = save_session_file(file("no/such/dir/s.json"), s);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().code(), ErrorCode::kUnavailable);
  EXPECT_NE(r.error().message().find("Could not save the session"), std::string::npos);
}

TEST_F(SessionIo, MalformedFileListsEveryProblemByField) {
  Session s(brick_wall());
  json j = session_to_json(s);
  j["version"] = 99;
  j["turns"] = json::array({json{{"said", 3}, {"status", "maybe"}, {"message", "x"}}});
  j["approved"] = "yes";
  {
    std::ofstream out(file("bad.json"));
    out << j.dump();
  }
  Diagnostics d;
  auto back = load_session_file(file("bad.json"), d);
  ASSERT_FALSE(back);
  EXPECT_EQ(back.error().code(), ErrorCode::kBadInput);
  const std::string all = d.joined();
  EXPECT_NE(all.find("version"), std::string::npos) << all;
  EXPECT_NE(all.find("turns[0].said: must be a string"), std::string::npos) << all;
  EXPECT_NE(all.find("turns[0].status"), std::string::npos) << all;
  EXPECT_NE(all.find("approved: must be true or false"), std::string::npos) << all;
  EXPECT_NE(back.error().message().find("bad.json"), std::string::npos);
}

TEST_F(SessionIo, NotJsonAndMissingFileAreBadInput) {
  {
    std::ofstream out(file("x.json"));
    out << "{ not json";
  }
  Diagnostics d1;
  auto a = load_session_file(file("x.json"), d1);
  ASSERT_FALSE(a);
  EXPECT_NE(d1.joined().find("not valid JSON"), std::string::npos);
  Diagnostics d2;
  auto b = load_session_file(file("missing.json"), d2);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code(), ErrorCode::kBadInput);
}

TEST_F(SessionIo, AcceptedTurnThatNoLongerReplaysIsAProblem) {
  Session s(brick_wall());
  ASSERT_EQ(s.apply(json::parse(kWall), "wall", "builtin").status, Status::kOk);
  json j = session_to_json(s);
  j["turns"][0]["primitives"] = json::parse(kFarLeft);  // an "ok" turn that now fails
  Diagnostics d;
  auto back = session_from_json(j, d);
  ASSERT_FALSE(back);
  EXPECT_NE(d.joined().find("turns[0]: was accepted when it was said"), std::string::npos) << d.joined();
}

TEST(SessionRestore, AnAcceptedTurnCannotBeRestoredWithoutReplay) {
  Session s(brick_wall());
  Turn t;
  t.status = Status::kOk;
  EXPECT_FALSE(s.restore_turn(t));
  EXPECT_TRUE(s.turns().empty());
}

}  // namespace
}  // namespace mortar::session

namespace mortar::session {
namespace {

// One turn that does two things reads as one sentence: "Went back 1 step; then moved the wall …"
// (the later clause goes on in lower case; a name such as Table_2 keeps its capital).
TEST(SessionMessages, ALaterClauseContinuesTheSentence) {
  Session s(brick_wall());
  ASSERT_EQ(s.apply(json::parse(R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])"), "wall", "test").status, Status::kOk);
  ASSERT_EQ(s.apply(json::parse(R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "backward", "magnitude_m": 0.1}])"), "back", "test").status, Status::kOk);
  const Turn& t = s.apply(json::parse(R"([{"op": "UNDO"}, {"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "left", "magnitude_m": 0.05}])"), "undo and left", "test");
  ASSERT_EQ(t.status, Status::kOk) << t.message;
  EXPECT_EQ(t.message.rfind("Went back 1 step; then moved the wall", 0), 0u) << t.message;
}

}  // namespace
}  // namespace mortar::session
