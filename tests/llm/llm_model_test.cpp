// The language-model backend and the building model: the prompt tells the model the scene has
// one, and a canned reply with BUILD_MODEL goes through the same schema and scene checks as the
// built-in interpreter's program, to the same plan.
#include <gtest/gtest.h>

#include "llm_test_util.hpp"
#include "mortar/llm/llm.hpp"

namespace mortar::llm {
namespace {

using nlohmann::json;

using testing::content;
using testing::QueueTransport;

// The paper's brick-wall scene with a model of 3 courses of 3 bricks.
scene::Scene scene_with_model() {
  scene::Scene s = testing::load_scene("brick_wall.json");
  scene::TargetStructure t;
  t.source = "wall.ifc";
  for (int k = 0; k < 3; ++k) {
    for (int i = 0; i < 3; ++i) {
      scene::TargetElement e;
      e.id = "#" + std::to_string(20 + 3 * k + i);
      e.ifc_type = "IfcBuildingElementPart";
      e.size = Vec3(0.215, 0.1025, 0.065);
      e.X_MO = make_pose(Vec3(i * 0.215, 0.0, 0.0325 + k * 0.065));
      t.elements.push_back(e);
    }
  }
  s.set_target_structure(t);
  return s;
}

ModelConfig config() {
  ModelConfig c;
  c.url = "http://127.0.0.1:9/v1";
  c.model = "fake";
  c.fallback = Fallback::kBuiltin;
  c.retry.sleep = [](double) {};
  return c;
}

TEST(LlmBuildModel, ACannedBuildModelReplyPlansTheModel) {
  auto t = std::make_shared<QueueTransport>();
  t->replies = {content(R"({"primitives":[{"op":"BUILD_MODEL","source":"Table_1","target":"Table_2","courses":2}]})")};
  auto llm = std::make_shared<LlmInterpreter>(config(), std::make_shared<interpret::BuiltinInterpreter>(), t);
  session::Session s(scene_with_model(), llm);
  const auto& turn = s.say("Build the wall from the model on Table 2, only the first two courses.");
  ASSERT_EQ(turn.status, session::Status::kOk) << turn.message;
  EXPECT_EQ(turn.backend, "llm:fake");
  EXPECT_EQ(s.plan().layout.placements.size(), 6u);
  // The prompt names the model and the primitive to build it with; the schema carries BUILD_MODEL.
  const std::string prompt = json::parse(t->requests.at(0).body)["messages"][0]["content"].get<std::string>();
  EXPECT_NE(prompt.find("building model (wall.ifc): 9 elements (9 IfcBuildingElementPart) in 3 courses"), std::string::npos)
      << prompt;
  EXPECT_NE(prompt.find("BUILD_MODEL"), std::string::npos);
  // The built-in interpreter reads the same words to the same plan.
  session::Session b(scene_with_model(), std::make_shared<interpret::BuiltinInterpreter>());
  const auto& bt = b.say("Build the wall from the model on Table 2, only the first two courses.");
  ASSERT_EQ(bt.status, session::Status::kOk) << bt.message;
  testing::expect_same_plan(s.plan(), b.plan());
}

TEST(LlmBuildModel, AReplyAskingForMoreCoursesThanTheModelHasIsRefusedAndThePlanKept) {
  auto t = std::make_shared<QueueTransport>();
  t->replies = {content(R"({"primitives":[{"op":"BUILD_MODEL","target":"Table_2","courses":7}]})")};
  auto llm = std::make_shared<LlmInterpreter>(config(), std::make_shared<interpret::BuiltinInterpreter>(), t);
  session::Session s(scene_with_model(), llm);
  const auto& turn = s.say("Build the model on Table 2, seven courses.");
  EXPECT_EQ(turn.status, session::Status::kInfeasible) << turn.message;
  EXPECT_NE(turn.message.find("has only 3 courses"), std::string::npos) << turn.message;
  EXPECT_TRUE(s.plan().layout.placements.empty());
}

}  // namespace
}  // namespace mortar::llm
