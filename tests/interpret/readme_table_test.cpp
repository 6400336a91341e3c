// Every sentence of the README's table of things you can say is run here, on the scene it is
// meant for, and must give the operation the table names. A sentence in the table that this
// test does not know fails it, so the table cannot grow without a test.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "mortar/interpret/interpreter.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace {

using mortar::interpret::BuiltinInterpreter;
using mortar::interpret::Context;
using mortar::interpret::Interpretation;

struct Row {
  std::string scene;
  std::vector<std::string> before;
  std::string first_op;  // the op of the program's first primitive; "?" a question, "!" a refusal
};

const std::map<std::string, Row>& rows() {
  static const std::map<std::string, Row> r = {
      {"stack the bricks from table one into a 3-course wall, 3 long, on the second table", {"brick_wall", {}, "WALL"}},
      {"lay nine bricks in a 3 by 3 grid on Table 2 with 5 cm gaps", {"brick_wall", {}, "GRID"}},
      {"build a quarter-circle wall of 12 bricks on the curve table", {"curved_site", {}, "ARC"}},
      {"lay 8 bricks in an arc of radius 1 m on the curve table", {"curved_site", {}, "ARC"}},
      {"make a ring of 12 blocks on the work table", {"curved_site", {}, "ARC"}},
      {"build a pyramid of 6 bricks on table 2", {"brick_wall", {}, "STEPPED"}},
      {"build stairs of 3 steps on table 2", {"brick_wall", {}, "STEPPED"}},
      {"racked wall on table 2, 3 courses, 3 bricks at the base", {"brick_wall", {}, "STEPPED"}},
      {"line up 4 beams from the stack on the assembly table, 20 cm apart", {"timber_beams", {}, "LINEAR"}},
      {"pile four bricks into a tower in the middle of table 2", {"brick_wall", {}, "STACK"}},
      {"put brick 4 on top of brick 5", {"brick_wall", {}, "PLACE"}},
      {"put brick 3 to the left of brick 2", {"brick_wall", {}, "PLACE"}},
      {"nudge the wall a bit toward the back", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "MOVE"}},
      {"move it 2 inches left relative to the robot", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "MOVE"}},
      {"rotate all beams 90 degrees", {"timber_beams", {"line up 5 beams on the assembly table"}, "ROTATE"}},
      {"turn the grid a quarter turn clockwise", {"brick_wall", {"a 3 by 3 grid of bricks on table 2"}, "ROTATE"}},
      {"turn it to the left", {"s4_pallet_high_table", {"Put one brick down in the middle of Table A."}, "ROTATE"}},
      {"push the wall flush with the front edge", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "ALIGN"}},
      {"centre it on the table", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "ALIGN"}},
      {"undo", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "UNDO"}},
      {"scratch that", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "UNDO"}},
      {"scrap that last move", {"brick_wall", {"build a wall of 2 layers of 3 on table 2", "move it 5 cm left"}, "UNDO"}},
      {"start over", {"brick_wall", {"build a wall of 2 layers of 3 on table 2"}, "RESET"}},
      {"put a two-course wall on the high table, three bricks to a course", {"s4_pallet_high_table", {}, "WALL"}},
      {"wall on tabel B 4 corses high, 2 bricks long", {"s4_pallet_high_table", {}, "WALL"}},
      {"make a stack of bricks on the layout table about a foot high", {"s5_robot_reversed", {}, "STACK"}},
      {"stack all the cubes into one tower", {"s1_bench_cubes", {}, "PLACE"}},
      {"line all eight cubes up along the front edge of the bench", {"s1_bench_cubes", {}, "LINEAR"}},
      {"put orange_cube on purple_cube on black_cube", {"s1_bench_cubes", {}, "PLACE"}},
      {"black at the bottom, white in the middle, red on top", {"s1_bench_cubes", {}, "PLACE"}},
      {"stack the crimson cube on the navy one", {"s1_bench_cubes", {}, "PLACE"}},
      {"could you lay one more course on the wall", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"build the tower up to five blocks", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"add a course to the wall and one block to the tower", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"two studs on the narrow table, 400 on centre", {"s3_narrow_studs", {}, "LINEAR"}},
      {"three studs on the narrow table, spaced 12 cm apart", {"s3_narrow_studs", {}, "LINEAR"}},
      {"run one course of four bricks along Table A's back edge, set 5 cm in from it", {"s4_pallet_high_table", {}, "WALL"}},
      {"a one-course wall of three bricks hard up against the front edge of table B", {"s4_pallet_high_table", {}, "WALL"}},
      {"go to the supply cart. pick up a brick. take it to the layout table and put it down in the middle",
       {"s5_robot_reversed", {}, "PLACE"}},
      {"make two towers: red, orange and yellow in one, green, blue and purple in the other", {"s1_bench_cubes", {}, "PLACE"}},
      {"make the wall one brick longer", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"start a second wall behind the existing one, same length, one course for now", {"s2_partial_wall_tower", {}, "WALL"}},
      {"put the cube on the bench", {"s1_bench_cubes", {}, "?"}},
      {"we need a small tower today", {"s1_bench_cubes", {}, "?"}},
      {"stack up two pyramids", {"s1_bench_cubes", {}, "!"}},
      {"how many cubes are on the bench?", {"s1_bench_cubes", {}, "QUERY"}},
      {"is there room for another course on the wall?", {"s2_partial_wall_tower", {}, "QUERY"}},
      {"how tall is the tower?", {"s2_partial_wall_tower", {}, "QUERY"}},
      {"put the tangerine block on the ivory one", {"s1_bench_cubes", {}, "PLACE"}},
      {"stack the lime cube on the charcoal cube", {"s1_bench_cubes", {}, "PLACE"}},
      {"put the magenta block on the tower", {"s6_tower_shelf", {}, "?"}},
      {"lay four of the greys in a row on the work table", {"s7_bricks_pavers", {}, "LINEAR"}},
      {"build a wall of two courses of four from the reds on the work table", {"s7_bricks_pavers", {}, "WALL"}},
      {"red on blue", {"s1_bench_cubes", {}, "PLACE"}},
      {"from the top down: yellow, green, blue", {"s1_bench_cubes", {}, "PLACE"}},
      {"first the white, then the yellow, last the purple, all in one stack", {"s1_bench_cubes", {}, "PLACE"}},
      {"put two more blocks on the tower", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"raise the tower by 24 cm", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"first one more course on the wall, then two more blocks on the tower", {"s2_partial_wall_tower", {}, "CONTINUE"}},
      {"add the black block and the red block to the tower", {"s6_tower_shelf", {}, "PLACE"}},
      {"a two-course wall of four on table 2", {"brick_wall", {}, "WALL"}},
      {"a single course of 4 bricks on Table 2", {"brick_wall", {}, "WALL"}},
      {"a 60 cm by 40 cm patch of pavers on the work table", {"s7_bricks_pavers", {}, "GRID"}},
      {"studs x3 on the narrow table, 200 c/c", {"s3_narrow_studs", {}, "LINEAR"}},
      {"stack all the cubes except the yellow one", {"s1_bench_cubes", {}, "PLACE"}},
      {"stack the back-row cubes", {"s1_bench_cubes", {}, "PLACE"}},
      {"stak the red cube on the blue one", {"s1_bench_cubes", {}, "PLACE"}},
      {"whack the red cube on the blue one", {"s1_bench_cubes", {}, "PLACE"}},
      {"shove the red cube 10 mil to the left", {"s1_bench_cubes", {}, "MOVE"}},
      {"put the red cube on the right of the black one", {"s1_bench_cubes", {}, "PLACE"}},
      {"put the black cube 5 cm in from the front edge, centred left to right", {"s1_bench_cubes", {}, "PLACE"}},
  };
  return r;
}

const mortar::scene::Scene& scene_named(const std::string& name) { return mortar::testing::case_scene(name); }

// The sentences of the first column of the README's table (split at " · ").
std::vector<std::string> readme_sentences() {
  std::ifstream f(std::string(MORTAR_SOURCE_DIR) + "/README.md");
  std::string line;
  bool in_table = false;
  std::vector<std::string> out;
  while (std::getline(f, line)) {
    if (line.find("Things you can say") != std::string::npos) in_table = true;
    if (!in_table) continue;
    if (line.rfind("| you say", 0) == 0 || line.rfind("|---", 0) == 0) continue;
    if (line.rfind("|", 0) != 0) {
      if (!out.empty()) break;
      continue;
    }
    const std::string cell = line.substr(2, line.find(" |", 2) - 2);
    std::size_t at = 0;
    while (true) {
      const std::size_t dot = cell.find(" \xC2\xB7 ", at);  // " · "
      out.push_back(cell.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
      if (dot == std::string::npos) break;
      at = dot + 4;
    }
  }
  return out;
}

Interpretation say(BuiltinInterpreter& in, Context& ctx, const std::string& text) {
  Interpretation r = in.interpret(text, ctx);
  mortar::interpret::PastTurn t{text, r.kind == Interpretation::Kind::kProgram ? "ok" : "needs_clarification",
                                r.message, r.program.normalized};
  if (r.kind == Interpretation::Kind::kProgram) {
    for (const auto& p : r.program.normalized) {
      const std::string op = p["op"];
      if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "PLACE")
        ctx.plan_tasks.push_back({op, p.value("source", ""), p.value("target", ""), {}});
    }
  }
  ctx.history.push_back(t);
  return r;
}

TEST(ReadmeTable, EveryRowIsUnderstood) {
  const auto sentences = readme_sentences();
  ASSERT_GE(sentences.size(), 20u) << "the README's table was not found";
  for (const auto& s : sentences) {
    SCOPED_TRACE("README: \"" + s + "\"");
    const auto it = rows().find(s);
    ASSERT_NE(it, rows().end()) << "this README sentence has no test in readme_table_test.cpp";
    BuiltinInterpreter in;
    Context ctx;
    ctx.scene = &scene_named(it->second.scene);
    for (const auto& b : it->second.before) say(in, ctx, b);
    const Interpretation r = say(in, ctx, s);
    if (it->second.first_op == "?" || it->second.first_op == "!") {
      // "!": a refusal, either words that are no task (rejected) or a task that cannot be done
      if (it->second.first_op == "?") EXPECT_EQ(r.kind, Interpretation::Kind::kClarify) << r.message;
      else EXPECT_TRUE(r.kind == Interpretation::Kind::kReject || r.kind == Interpretation::Kind::kInfeasible) << r.message;
      continue;
    }
    ASSERT_EQ(r.kind, Interpretation::Kind::kProgram) << r.message;
    ASSERT_FALSE(r.program.normalized.empty());
    EXPECT_EQ(r.program.normalized[0].value("op", ""), it->second.first_op) << r.program.normalized.dump();
  }
}

}  // namespace
