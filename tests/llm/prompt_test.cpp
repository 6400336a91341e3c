// Verifies the generated prompt against its sources: the schema file (primitives::schema()),
// the scene file and the conversation; that worked examples validate; and reports the prompt's
// size for the paper's scene (estimate: ceil(chars / 4)) against the paper's ~800 tokens.
#include "mortar/llm/prompt.hpp"

#include <gtest/gtest.h>

#include "llm_test_util.hpp"
#include "mortar/primitives/primitives.hpp"

namespace mortar::llm {
namespace {

using nlohmann::json;
using testing::load_scene;

TEST(ReplySchema, IsBuiltFromThePrimitiveSchema) {
  const json& r = reply_schema();
  EXPECT_EQ(r["type"], "object");
  EXPECT_EQ(r["$defs"], primitives::schema()["$defs"]);
  EXPECT_EQ(r["properties"]["primitives"]["items"], primitives::schema()["items"]);
  EXPECT_EQ(r["properties"]["primitives"]["maxItems"], primitives::schema()["maxItems"]);
  EXPECT_TRUE(r["properties"].contains("clarification"));
  EXPECT_TRUE(r["properties"].contains("reject"));
  EXPECT_EQ(r["additionalProperties"], false);
}

TEST(SceneSummary, NamesTypesSizesColoursAndSupports) {
  const auto s = scene_summary(load_scene("brick_wall.json"));
  EXPECT_NE(s.find("- brick_1 … brick_9 (9): brick, 0.215 x 0.1025 x 0.065 m, red"), std::string::npos) << s;
  EXPECT_NE(s.find("; on Table_1.\n"), std::string::npos) << s;
  EXPECT_NE(s.find("Table_2: table, 1 x 0.6 x 0.75 m, grey, \"work table\"; on the floor."), std::string::npos) << s;
  const auto t = scene_summary(load_scene("timber_beams.json"));
  EXPECT_NE(t.find("beam_1 … beam_5 (5): beam"), std::string::npos) << t;
  EXPECT_NE(t.find("piled on Stack_1 (beam_1 at the bottom)"), std::string::npos) << t;
  // No coordinates in the summary: the model must not be tempted to use them.
  EXPECT_EQ(s.find("xyz"), std::string::npos);
  EXPECT_EQ(s.find("-1.25"), std::string::npos);
}

TEST(WorkedExamples, AreRealProgramsForTheScene) {
  for (const char* file : {"brick_wall.json", "timber_beams.json"}) {
    const auto scene = load_scene(file);
    const auto ex = worked_examples(scene);
    EXPECT_GE(ex.size(), 5u) << file;
    bool clarify = false, reject = false;
    for (const auto& e : ex) {
      if (e.reply.contains("primitives")) {
        Diagnostics d;
        EXPECT_TRUE(primitives::parse_program(e.reply["primitives"], scene, d)) << e.said << ": " << d.joined();
      }
      clarify = clarify || e.reply.contains("clarification");
      reject = reject || e.reply.contains("reject");
    }
    EXPECT_TRUE(clarify && reject) << file;
  }
}

TEST(SystemPrompt, HoldsSchemaConventionsSceneAndExamples) {
  const auto scene = load_scene("brick_wall.json");
  const std::string p = system_prompt(scene);
  json schema = primitives::schema();
  for (const char* k : {"$schema", "$id", "title"}) schema.erase(k);
  EXPECT_NE(p.find(schema.dump()), std::string::npos);
  EXPECT_NE(p.find("left/right = -x/+x"), std::string::npos);
  EXPECT_NE(p.find("never the robot"), std::string::npos);
  EXPECT_NE(p.find(scene_summary(scene)), std::string::npos);
  EXPECT_NE(p.find(R"({"op":"WALL","layers":2,"object_type":"brick","per_layer":2,"source":"Table_1","target":"Table_2"})"), std::string::npos) << p;
  EXPECT_EQ(system_prompt(scene), p) << "the prompt is deterministic";
}

TEST(UserMessage, CarriesHistoryPlanAndTheUtteranceBetweenMarkers) {
  interpret::Context ctx;
  ctx.history.push_back({"build a wall", "ok", "Planned…", json::parse(R"([{"op":"WALL"}])")});
  ctx.plan_tasks.push_back({"WALL", "Table_1", "Table_2", {"brick_1", "brick_2", "brick_3"}});
  const std::string m = user_message("move it left", ctx);
  EXPECT_NE(m.find("1. User: \"build a wall\" -> ok, primitives [{\"op\":\"WALL\"}]"), std::string::npos) << m;
  EXPECT_NE(m.find("- WALL from Table_1 on Table_2: brick_1 … brick_3 (3)"), std::string::npos) << m;
  EXPECT_NE(m.find("<<<\nmove it left\n>>>"), std::string::npos) << m;
  EXPECT_NE(user_message("x", interpret::Context{}).find("Current plan: empty."), std::string::npos);
}

// The number in docs/LLM.md. The paper's prompt was ~800 tokens; ours carries the whole schema
// file (descriptions included), so it is larger. Estimate: ceil(chars / 4).
TEST(PromptSize, PaperSceneTokenEstimate) {
  const auto scene = load_scene("brick_wall.json");
  interpret::Context ctx;
  ctx.scene = &scene;
  const std::string sys = system_prompt(scene);
  const std::string user = user_message(testing::kPaperWallSaid, ctx);
  const std::size_t tokens = estimate_tokens(sys) + estimate_tokens(user);
  std::cout << "[prompt] brick_wall.json: system " << sys.size() << " chars, user " << user.size()
            << " chars, estimate " << tokens << " tokens (chars/4)\n";
  EXPECT_EQ(estimate_tokens("abcd"), 1u);
  EXPECT_EQ(estimate_tokens("abcde"), 2u);
  EXPECT_GT(tokens, 800u);
  EXPECT_LT(tokens, 8000u) << "the prompt grew; update docs/LLM.md (and the context it asks of a local server)";
}

}  // namespace
}  // namespace mortar::llm
