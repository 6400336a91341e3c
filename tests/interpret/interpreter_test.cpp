// Verifies interpret/interpreter.hpp's BuiltinInterpreter as a caller sees it: the same words
// always give the same reading; text that is too long, has control characters, is empty or
// comes without a scene is refused with a sentence saying why; confidence drops for typos and
// for guessed details. The sentence-by-sentence table is interpret_cases_test.cpp.
#include "mortar/interpret/interpreter.hpp"

#include <gtest/gtest.h>

#include <string>

#include "../support/scenes.hpp"

namespace {

using mortar::interpret::BuiltinInterpreter;
using mortar::interpret::Context;
using mortar::interpret::Interpretation;

const mortar::scene::Scene& scene_named(const std::string& name) { return mortar::testing::case_scene(name); }

TEST(InterpretSentences, Deterministic) {
  const auto& scene = scene_named("brick_wall");
  for (const char* s : {"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.",
                        "move the bricks slightly to the left", "build a wall", "what's the weather"}) {
    BuiltinInterpreter a, b;
    Context ca, cb;
    ca.scene = cb.scene = &scene;
    const auto ra = a.interpret(s, ca);
    const auto rb = b.interpret(s, cb);
    EXPECT_EQ(ra.program.normalized, rb.program.normalized);
    EXPECT_EQ(ra.message, rb.message);
    EXPECT_EQ(ra.confidence, rb.confidence);
  }
}

TEST(InterpretSentences, OverlongAndControlCharactersAreRejected) {
  const auto& scene = scene_named("brick_wall");
  BuiltinInterpreter in;
  Context ctx;
  ctx.scene = &scene;
  std::string longtext = "build a wall on Table 2 with 3 layers of 3 ";
  while (longtext.size() <= 1000) longtext += "please ";
  const auto r1 = in.interpret(longtext, ctx);
  EXPECT_EQ(r1.kind, Interpretation::Kind::kReject);
  EXPECT_NE(r1.message.find("1000"), std::string::npos);
  const auto r2 = in.interpret(std::string("build a wall\x01 on Table 2"), ctx);
  EXPECT_EQ(r2.kind, Interpretation::Kind::kReject);
  EXPECT_NE(r2.message.find("control characters"), std::string::npos);
  const auto r3 = in.interpret("", ctx);
  EXPECT_EQ(r3.kind, Interpretation::Kind::kReject);
  Context none;
  EXPECT_EQ(in.interpret("build a wall", none).kind, Interpretation::Kind::kReject);
}

TEST(InterpretSentences, ConfidenceDropsForTyposAndGuesses) {
  const auto& scene = scene_named("brick_wall");
  BuiltinInterpreter in;
  Context ctx;
  ctx.scene = &scene;
  const auto clean = in.interpret("Pick bricks from Table 1 and build a wall on Table 2 with 3 layers, 3 bricks per layer", ctx);
  const auto typo = in.interpret("Pick bircks from Tabel 1 and build a wall on Table 2 with 3 layers, 3 bricks per layer", ctx);
  const auto guess = in.interpret("build a wall with 3 layers", ctx);
  ASSERT_EQ(clean.kind, Interpretation::Kind::kProgram);
  ASSERT_EQ(typo.kind, Interpretation::Kind::kProgram);
  ASSERT_EQ(guess.kind, Interpretation::Kind::kProgram);
  EXPECT_GE(clean.confidence, 0.9);
  EXPECT_LT(typo.confidence, clean.confidence);
  EXPECT_LT(guess.confidence, clean.confidence);
  EXPECT_EQ(clean.program.normalized, typo.program.normalized);
}

}  // namespace
