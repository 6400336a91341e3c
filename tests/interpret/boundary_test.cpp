// Verifies the interpreter's exit (the typed boundary): a draft's JSON programs and readings
// leave as typed, validated primitives::Program values; a program the schema or the scene
// rejects becomes a rejection that says so, never a plan; questions, refusals and the
// built-in interpreter's answers cross the same way.
#include <gtest/gtest.h>

#include "draft.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::interpret::internal {
namespace {

using nlohmann::json;

scene::Scene wall_scene() { return mortar::testing::load_example("brick_wall.json"); }

TEST(Boundary, ReadingsLeaveTypedAndValidated) {
  const auto scene = wall_scene();
  Draft d;
  d.kind = Draft::Kind::kProgram;
  d.readings = {{json::parse(R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "left", "magnitude_m": 0.1}])"),
                 "left as the table sees it"},
                {json::parse(R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "right", "magnitude_m": 0.1}])"),
                 "left as the robot sees it"}};
  const interpret::Interpretation in = finish(d, &scene);
  ASSERT_EQ(in.kind, interpret::Interpretation::Kind::kProgram) << in.message;
  ASSERT_EQ(in.readings.size(), 2u);
  const auto* m = std::get_if<primitives::Move>(&in.readings[1].program.items.front());
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->direction, "right");
  EXPECT_DOUBLE_EQ(m->magnitude, 0.1);
  EXPECT_EQ(in.readings[1].says, "left as the robot sees it");
  EXPECT_EQ(in.readings[1].program.normalized[0]["op"], "MOVE");
}

TEST(Boundary, AProgramTheSchemaOrTheSceneRejectsIsARejection) {
  const auto scene = wall_scene();
  Draft d;
  d.kind = Draft::Kind::kProgram;
  d.primitives = json::parse(R"([{"op": "WALL", "source": "Table_9", "target": "Table_2", "layers": 3, "per_layer": 3}])");
  const interpret::Interpretation in = finish(d, &scene);
  EXPECT_EQ(in.kind, interpret::Interpretation::Kind::kReject);
  // the part of the request that could not be read, in the user's words, never the schema's path
  EXPECT_NE(in.message.find("where to take them from"), std::string::npos) << in.message;
  EXPECT_EQ(in.message.find("primitives"), std::string::npos) << in.message;
  EXPECT_TRUE(in.program.items.empty());
}

TEST(Boundary, TheBuiltinInterpreterHandsOverTypedPrograms) {
  const auto scene = wall_scene();
  BuiltinInterpreter b;
  Context ctx;
  ctx.scene = &scene;
  const auto wall = b.interpret("Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.", ctx);
  ASSERT_EQ(wall.kind, interpret::Interpretation::Kind::kProgram) << wall.message;
  const auto* w = std::get_if<primitives::Wall>(&wall.program.items.front());
  ASSERT_NE(w, nullptr);
  EXPECT_EQ(w->layers, 3);
  EXPECT_EQ(w->per_layer, 3);
  const auto q = b.interpret("how many bricks are on table 1?", ctx);
  ASSERT_EQ(q.kind, interpret::Interpretation::Kind::kProgram) << q.message;
  EXPECT_TRUE(std::holds_alternative<primitives::Query>(q.program.items.front()));
}

}  // namespace
}  // namespace mortar::interpret::internal
