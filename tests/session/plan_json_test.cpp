// Verifies session/plan_json.hpp against CONTRACT §4 on the paper's wall: every field of a turn's
// object, the six-step cycle per placement in the contract's order, joints in degrees that are
// the plan's own, the extra keys only where they belong (trajectory behind its option, choices on
// a question); and the summary a person reads, with its status mark.
#include "mortar/session/plan_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "../support/scenes.hpp"
#include "mortar/session/session.hpp"

namespace mortar::session {
namespace {

using nlohmann::json;

const char* kWall =
    R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])";

TEST(PlanJson, ATurnHasEveryFieldOfTheContract) {
  Session s(mortar::testing::load_example("brick_wall.json"));
  const Turn& t = s.apply(json::parse(kWall), "build the wall", "test");
  ASSERT_EQ(t.status, Status::kOk) << t.message;
  const json j = turn_to_json(t, s.plan(), s.scene());
  for (const char* key : {"turn", "said", "status", "message", "primitives", "robot", "placements", "motions"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["turn"], 1);
  EXPECT_EQ(j["said"], "build the wall");
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["backend"], "test");
  EXPECT_EQ(j["robot"]["model"], "kuka_kr60_3");
  EXPECT_NEAR(j["robot"]["tool"]["xyz"][2].get<double>(), 0.20, 1e-12);  // the scene's 200 mm tool
  ASSERT_EQ(j["placements"].size(), 9u);
  EXPECT_EQ(j["placements"][0]["object"], s.plan().layout.placements[0].object);
  ASSERT_EQ(j["motions"].size(), 54u);
  const char* steps[] = {"approach", "descend", "grasp", "lift", "transfer", "release"};
  const char* gripper[] = {"open", "open", "closed", "closed", "closed", "open"};
  for (std::size_t i = 0; i < 54; ++i) {
    const json& m = j["motions"][i];
    EXPECT_EQ(m["step"], steps[i % 6]) << "motion " << i;
    EXPECT_EQ(m["gripper"], gripper[i % 6]) << "motion " << i;
    EXPECT_EQ(m["object"], j["placements"][i / 6]["object"]) << "motion " << i;
    ASSERT_EQ(m["joints_deg"].size(), 6u);
    for (std::size_t a = 0; a < 6; ++a) {
      EXPECT_NEAR(m["joints_deg"][a].get<double>(), rad_to_deg(s.plan().motions[i].joints[a]), 1e-8)
          << "motion " << i << " A" << a + 1;
    }
  }
  EXPECT_TRUE(j.contains("cycle_times"));
  EXPECT_FALSE(j.contains("trajectory")) << "the trajectory is behind its option";
  EXPECT_FALSE(j.contains("choices"));
  EXPECT_FALSE(j.contains("answer"));
  JsonOptions with;
  with.trajectory = true;
  EXPECT_TRUE(turn_to_json(t, s.plan(), s.scene(), with).contains("trajectory"));
}

TEST(PlanJson, ARefusedTurnShowsThePlanAsItWas) {
  Session s(mortar::testing::load_example("brick_wall.json"));
  ASSERT_EQ(s.apply(json::parse(kWall), "wall", "test").status, Status::kOk);
  const json before = turn_to_json(s.turns().back(), s.plan(), s.scene());
  const Turn& bad = s.apply(json::parse(R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"},
                                             "direction": "left", "magnitude_m": 2.0}])"), "far left", "test");
  ASSERT_EQ(bad.status, Status::kInfeasible) << bad.message;
  const json j = turn_to_json(bad, s.plan(), s.scene());
  EXPECT_EQ(j["status"], "infeasible");
  EXPECT_EQ(j["turn"], 2);
  EXPECT_EQ(j["placements"], before["placements"]);
  EXPECT_EQ(j["motions"], before["motions"]);
}

TEST(PlanJson, TheSummaryMarksTheStatusAndListsPlacements) {
  Session s(mortar::testing::load_example("brick_wall.json"));
  const Turn& t = s.apply(json::parse(kWall), "wall", "test");
  ASSERT_EQ(t.status, Status::kOk) << t.message;
  const std::string brief = turn_summary(t, s.plan(), /*verbose=*/false);
  EXPECT_EQ(brief, "[ok] " + t.message + "\n");
  const std::string full = turn_summary(t, s.plan(), /*verbose=*/true);
  EXPECT_NE(full.find(" 1. " + s.plan().layout.placements[0].object), std::string::npos) << full;
  EXPECT_NE(full.find(" 9. "), std::string::npos) << full;
  EXPECT_NE(full.find("cycle time"), std::string::npos) << full;
  Turn q;
  q.status = Status::kNeedsClarification;
  q.message = "Which table?";
  q.choices = {"Table_1", "Table_2"};
  EXPECT_EQ(turn_summary(q, s.plan(), true), "[question] Which table?\n  choices: [Table_1] [Table_2]\n");
  const json jq = turn_to_json(q, s.plan(), s.scene());
  EXPECT_EQ(jq["status"], "needs_clarification");
  EXPECT_EQ(jq["choices"], json({"Table_1", "Table_2"}));
}

}  // namespace
}  // namespace mortar::session
