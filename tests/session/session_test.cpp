// Verifies the session side of primitive program v2: questions are answered in words with the
// plan unchanged (CONTRACT §4), programs of several steps apply in order, all or none, and
// readings of an ambiguous sentence are decided by planning each one (DESIGN9).
#include <gtest/gtest.h>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/plan_json.hpp"
#include "mortar/session/session.hpp"
#include "../support/scenes.hpp"

namespace mortar::session {
namespace {

using nlohmann::json;

scene::Scene load(const std::string& path) { return mortar::testing::load_scene(path); }

constexpr const char* kWall = R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "layers": 3, "per_layer": 3}])";

TEST(SessionQuery, AQuestionIsAnsweredAndThePlanStaysAsItWas) {
  Session s(load("examples/scenes/brick_wall.json"));
  ASSERT_EQ(s.apply(json::parse(kWall), "the paper's wall", "builtin").status, Status::kOk);
  const auto before = s.plan().layout.placements.size();
  const std::size_t depth = s.undo_depth();
  const Turn& t = s.apply(json::parse(R"([{"op": "QUERY", "ask": "height"}])"), "how tall will it be?", "builtin");
  EXPECT_EQ(t.status, Status::kOk);
  EXPECT_TRUE(t.answer);
  EXPECT_TRUE(t.primitives.empty());
  EXPECT_NE(t.message.find("0.20 m high (3 courses)"), std::string::npos) << t.message;
  EXPECT_EQ(s.plan().layout.placements.size(), before);
  EXPECT_EQ(s.undo_depth(), depth);
  const json j = turn_to_json(t, s.plan(), s.scene(), {});
  EXPECT_EQ(j["answer"], true);
  EXPECT_EQ(j["placements"].size(), before);
}

TEST(SessionQuery, RoomForAnotherCourseIsTriedNotPlanned) {
  Session s(load("tests/data/scenes9/s2_partial_wall_tower.json"));
  const Turn& yes = s.apply(json::parse(R"([{"op": "QUERY", "ask": "room_for_more", "about": "brick_21"}])"),
                            "is there room for another course?", "builtin");
  EXPECT_EQ(yes.status, Status::kOk);
  EXPECT_EQ(yes.message.rfind("Yes, there is room for another course", 0), 0u) << yes.message;
  const Turn& no = s.apply(json::parse(R"([{"op": "QUERY", "ask": "room_for_more", "about": "brick_21", "layers": 4}])"),
                           "room for four more?", "builtin");
  EXPECT_EQ(no.status, Status::kOk);
  EXPECT_EQ(no.message.rfind("No, there is no room for 4 more courses", 0), 0u) << no.message;
  EXPECT_TRUE(s.plan().layout.placements.empty());
  const Turn& left = s.apply(json::parse(R"([{"op": "QUERY", "ask": "remaining", "about": "Brick_Pallet"}])"),
                             "which bricks are still on the pallet?", "builtin");
  EXPECT_NE(left.message.find("12 objects are still on Brick_Pallet"), std::string::npos) << left.message;
}

TEST(SessionProgram, SeveralStepsApplyInOrderAllOrNone) {
  Session s(load("tests/data/scenes9/s2_partial_wall_tower.json"));
  const Turn& both = s.apply(json::parse(R"([{"op": "CONTINUE", "structure": "brick_21", "add_layers": 1},
                                             {"op": "CONTINUE", "structure": "block_1", "add_count": 1}])"),
                             "add a course to the wall and one block to the tower", "builtin");
  ASSERT_EQ(both.status, Status::kOk) << both.message;
  EXPECT_EQ(s.plan().layout.placements.size(), 5u);
  const Turn& bad = s.apply(json::parse(R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 1},
                                            {"op": "CONTINUE", "structure": "brick_21", "add_layers": 9}])"),
                            "one more block, then nine courses", "builtin");
  EXPECT_EQ(bad.status, Status::kInfeasible);
  EXPECT_EQ(s.plan().layout.placements.size(), 5u) << "the first step must not stay applied";
}

// An interpreter that answers with the readings it was given.
class ReadingsInterpreter : public interpret::Interpreter {
 public:
  explicit ReadingsInterpreter(std::vector<interpret::Reading> r) : readings_(std::move(r)) {}
  interpret::Interpretation interpret(std::string_view, const interpret::Context&) override {
    interpret::Interpretation in;
    in.kind = interpret::Interpretation::Kind::kProgram;
    in.readings = readings_;
    return in;
  }

 private:
  std::vector<interpret::Reading> readings_;
};

// A reading arrives typed: the interpreter validated it before handing it over.
interpret::Reading move_reading(const std::string& dir, const std::string& says, double m = 0.1) {
  primitives::Move mv;
  mv.direction = dir;
  mv.magnitude = m;
  return {primitives::make_program({mv}), says};
}

TEST(SessionReadings, FeasibleReadingsThatDifferAreAskedAbout) {
  auto interp = std::make_shared<ReadingsInterpreter>(std::vector<interpret::Reading>{
      move_reading("left", "left as the table sees it"), move_reading("right", "left as the robot sees it")});
  Session s(load("examples/scenes/brick_wall.json"));
  ASSERT_EQ(s.apply(json::parse(kWall), "the paper's wall", "builtin").status, Status::kOk);
  s.set_interpreter(interp);
  const auto before = s.plan().layout.placements.front().X_W_to.translation();
  const Turn& t = s.say("move it left");
  EXPECT_EQ(t.status, Status::kNeedsClarification);
  EXPECT_EQ(t.message, "Do you mean left as the table sees it or left as the robot sees it?");
  EXPECT_EQ(t.choices.size(), 2u);
  EXPECT_TRUE(s.plan().layout.placements.front().X_W_to.translation().isApprox(before));
}

TEST(SessionReadings, TheOnlyFeasibleOneOrOneResultIsTaken) {
  Session s(load("examples/scenes/brick_wall.json"));
  ASSERT_EQ(s.apply(json::parse(kWall), "the paper's wall", "builtin").status, Status::kOk);
  s.set_interpreter(std::make_shared<ReadingsInterpreter>(std::vector<interpret::Reading>{
      move_reading("left", "far left", 3.0), move_reading("right", "a little right", 0.05)}));
  const Turn& one = s.say("move it");
  EXPECT_EQ(one.status, Status::kOk) << one.message;
  EXPECT_NE(one.message.find("right"), std::string::npos) << one.message;
  s.set_interpreter(std::make_shared<ReadingsInterpreter>(std::vector<interpret::Reading>{
      move_reading("left", "left", 0.05), move_reading("left", "the same left", 0.05)}));
  EXPECT_EQ(s.say("move it left").status, Status::kOk);
  s.set_interpreter(std::make_shared<ReadingsInterpreter>(std::vector<interpret::Reading>{
      move_reading("left", "far left", 3.0), move_reading("right", "far right", 3.0)}));
  const std::size_t depth = s.undo_depth();
  const Turn& none = s.say("move it far");
  EXPECT_EQ(none.status, Status::kInfeasible);
  EXPECT_NE(none.message.find("left"), std::string::npos) << "the first reading's refusal: " << none.message;
  EXPECT_EQ(s.undo_depth(), depth);
}

}  // namespace
}  // namespace mortar::session
