// Verifies the built-in interpreter's reading of masons' words (issue 14) on
// examples/scenes/masonry_yard.json: the bond, an L-corner's return leg, an opening's width and
// height, the 10 mm joint cut bricks imply, and that an opening's metres are no joint or height.
#include <gtest/gtest.h>

#include <string>

#include "../support/scenes.hpp"
#include "mortar/interpret/interpreter.hpp"

namespace {

using mortar::interpret::BuiltinInterpreter;
using mortar::interpret::Context;
using mortar::interpret::Interpretation;
using nlohmann::json;

json wall_of(const std::string& text) {
  static const auto scene = mortar::testing::load_example("masonry_yard.json");
  BuiltinInterpreter in;
  Context ctx;
  ctx.scene = &scene;
  const Interpretation r = in.interpret(text, ctx);
  EXPECT_EQ(r.kind, Interpretation::Kind::kProgram) << text << ": " << r.message;
  if (r.kind != Interpretation::Kind::kProgram || r.program.normalized.empty()) return json::object();
  return r.program.normalized[0];
}

TEST(MasonryWords, BondsByName) {
  EXPECT_EQ(wall_of("lay 4 courses of 4 in English bond on the build table")["bond"], "english");
  EXPECT_EQ(wall_of("flemish bond on the build table, 4 courses, 3 stretchers a course")["bond"], "flemish");
  const json run = wall_of("5 courses of 4 on the build table, stretcher bond, halves at the ends");
  EXPECT_EQ(run["bond"], "running");
  EXPECT_DOUBLE_EQ(run["joint_gap_m"].get<double>(), 0.01) << "cut bricks imply a 10 mm joint";
  EXPECT_EQ(run["layers"], 5);
  EXPECT_EQ(run["per_layer"], 4);
  EXPECT_FALSE(run.contains("source")) << "wholes and halves come from whichever supply holds them";
}

TEST(MasonryWords, SaidJointWins) {
  EXPECT_DOUBLE_EQ(wall_of("5 courses of 4 in running bond on the build table with 8 mm joints")["joint_gap_m"].get<double>(), 0.008);
}

TEST(MasonryWords, LCornerReturnLeg) {
  const json l = wall_of("build an L-shaped wall on the build table, 4 courses high, 4 bricks along the front and 3 in the return");
  EXPECT_EQ(l["per_layer"], 4);
  EXPECT_EQ(l["layers"], 4);
  EXPECT_EQ(l["corner"]["return_per_layer"], 3);
  EXPECT_EQ(l["bond"], "running");
  const json r = wall_of("an L wall on the build table, 4 courses, 4 along and a return of 3, corner at the right end");
  EXPECT_EQ(r["corner"]["return_per_layer"], 3);
  EXPECT_EQ(r["corner"]["at"], "right");
}

TEST(MasonryWords, OpeningWidthIsNoJointOrHeight) {
  const json d = wall_of("build a wall of 5 courses, 8 bricks a course, on the build table and leave a 0.9 m gap in the middle for a door");
  EXPECT_DOUBLE_EQ(d["opening"]["width_m"].get<double>(), 0.9);
  EXPECT_FALSE(d.contains("height_m"));
  EXPECT_DOUBLE_EQ(d["joint_gap_m"].get<double>(), 0.01);
  const json w = wall_of("wall on the build table 8 bricks long 5 courses high with a window opening 0.45 m wide and 0.2 m high");
  EXPECT_DOUBLE_EQ(w["opening"]["width_m"].get<double>(), 0.45);
  EXPECT_DOUBLE_EQ(w["opening"]["height_m"].get<double>(), 0.2);
}

}  // namespace
