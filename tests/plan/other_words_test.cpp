// Verifies the planner's side of other people's words (issue 9) on scenes of tests/data/
// scenes_genp: refusals that say "does not fit" (or "overlap") first and give the way out; a
// row of wide objects spread evenly where it fits; a stated pitch kept or refused, never
// widened; a stated front-to-back run never turned; CONTINUE taking its objects from another
// supply than the table the structure stands on, by a height to add; questions about the
// scene (colours, sizes, where, is there, what is on, courses, a standing tower's height).
#include <gtest/gtest.h>

#include "v2_fixture.hpp"
#include "../support/scenes.hpp"

namespace mortar::plan {
namespace {

using testing::apply;
using testing::apply_reachable;

scene::Scene load_genp(const std::string& name) { return mortar::testing::load_data("scenes_genp/" + name); }

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }

std::string ask(const Layout& l, const std::string& query, const scene::Scene& s) {
  Diagnostics d;
  auto prog = primitives::parse_program(nlohmann::json::parse(query), s, d);
  EXPECT_TRUE(prog) << d.joined();
  auto a = answer(l, std::get<primitives::Query>(prog->items.front()), s);
  EXPECT_TRUE(a) << a.error().message();
  return a ? *a : std::string();
}

TEST(OtherWords, ARowThatDoesNotFitSaysSoFirstAndHowManyFit) {
  const auto s = load_genp("narrow_site.json");
  auto l = apply({}, R"([{"op": "LINEAR", "source": "Brick_Pallet", "target": "Long_Bench", "count": 14}])", s);
  ASSERT_FALSE(l);
  const std::string m = l.error().message();
  EXPECT_TRUE(starts_with(m, "A row of 14 bricks does not fit along Long_Bench: it needs 1.50 m")) << m;
  EXPECT_NE(m.find("Ask for at most 12 bricks"), std::string::npos) << m;
  auto twelve = apply({}, R"([{"op": "LINEAR", "source": "Brick_Pallet", "target": "Long_Bench", "count": 12}])", s);
  EXPECT_TRUE(twelve) << twelve.error().message();
}

TEST(OtherWords, WideObjectsSpreadEvenlyWhereTheyFit) {
  // Four 0.20 m pavers end to end need 0.81 m; the deck has 1.09 m: it fits, in place.
  const auto s = load_genp("deck_pavers.json");
  auto l = apply_reachable({}, R"([{"op": "LINEAR", "source": "Deck_Table", "target": "Deck_Table", "count": 4,
                                    "orientation": "perpendicular"}])", s);
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 4u);
}

TEST(OtherWords, AStatedPitchIsKeptOrRefusedNeverWidened) {
  const auto s = load_genp("narrow_site.json");
  auto close = apply({}, R"([{"op": "GRID", "target": "Small_Table", "rows": 2, "columns": 2, "pitch_m": 0.1}])", s);
  ASSERT_FALSE(close);
  EXPECT_NE(close.error().message().find("does not fit"), std::string::npos) << close.error().message();
  EXPECT_NE(close.error().message().find("overlap"), std::string::npos) << close.error().message();
  auto kept = apply({}, R"([{"op": "GRID", "target": "Small_Table", "rows": 2, "columns": 2, "pitch_m": 0.25}])", s);
  ASSERT_TRUE(kept) << kept.error().message();
  const Vec3 a = kept->placements[0].X_W_to.translation(), b = kept->placements[1].X_W_to.translation();
  EXPECT_NEAR((a - b).norm(), 0.25, 1e-6);
}

TEST(OtherWords, AStatedFrontToBackRunIsNotTurned) {
  const auto s = load_genp("narrow_site.json");
  auto l = apply({}, R"([{"op": "LINEAR", "source": "Timber_Rack", "target": "Long_Bench", "count": 1,
                          "orientation": "perpendicular", "along": "front_back"}])", s);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message().find("does not fit on Long_Bench running front to back"), std::string::npos)
      << l.error().message();
  auto lr = apply({}, R"([{"op": "LINEAR", "source": "Timber_Rack", "target": "Long_Bench", "count": 1,
                           "orientation": "perpendicular"}])", s);
  EXPECT_TRUE(lr) << lr.error().message();
}

TEST(OtherWords, ContinueTakesFromAnotherSupplyNeverTheStand) {
  const auto s = load_genp("stand_and_cart.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "block_2", "add_count": 2}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 2u);
  for (const auto& p : l->placements) EXPECT_TRUE(s.rests_on(p.object, "Block_Shelf")) << p.object;
  // A height to add is whole objects of the tower's height; a wall's, whole courses.
  auto taller = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "block_1", "add_height_m": 0.2}])", s);
  ASSERT_TRUE(taller) << taller.error().message();
  EXPECT_EQ(taller->placements.size(), 2u);
  auto wall = apply({}, R"([{"op": "CONTINUE", "structure": "brick_2", "add_height_m": 0.13}])", s);
  ASSERT_TRUE(wall) << wall.error().message();
  EXPECT_EQ(wall->placements.size(), 6u);
  for (const auto& p : wall->placements) EXPECT_TRUE(s.rests_on(p.object, "Brick_Cart")) << p.object;
  auto many = apply({}, R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 10}])", s);
  ASSERT_FALSE(many);
  EXPECT_NE(many.error().message().find("Ask for at most 4"), std::string::npos) << many.error().message();
}

TEST(OtherWords, ContinueUsesTheLooseOnesBesideItOnlyWhenNoOtherSupplyHasAny) {
  const auto s = load_genp("stand_and_cart.json");
  auto four = apply({}, R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 4}])", s);
  ASSERT_TRUE(four) << four.error().message();
  auto fifth = apply(*four, R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 1}])", s);
  ASSERT_TRUE(fifth) << fifth.error().message();
  EXPECT_GE(fifth->index_of("block_4"), 0);
}

TEST(OtherWords, MoreOnAPileComeFromAnotherHolderNeverItsOwnTable) {
  const auto s = load_genp("stand_and_cart.json");
  auto two = apply({}, R"([{"op": "PLACE", "on_top_of": "block_3", "object_type": "block", "count": 2}])", s);
  ASSERT_TRUE(two) << two.error().message();
  for (const auto& p : two->placements) EXPECT_TRUE(s.rests_on(p.object, "Block_Shelf")) << p.object;
  // With the shelf's blocks left out, the loose one beside the tower on its stand (never the
  // tower's own blocks).
  auto loose = apply({}, R"([{"op": "PLACE", "on_top_of": "block_3", "object_type": "block", "count": 1,
                              "exclude": ["block_5", "block_6", "block_7", "block_8"]}])", s);
  ASSERT_TRUE(loose) << loose.error().message();
  ASSERT_EQ(loose->placements.size(), 1u);
  EXPECT_EQ(loose->placements.front().object, "block_4");
}

TEST(OtherWords, QuestionsAboutTheScene) {
  const auto play = load_genp("play_table_blocks.json");
  EXPECT_EQ(ask({}, R"([{"op": "QUERY", "ask": "colour", "about": {"by": "type", "type": "block"}}])", play),
            "The blocks are all red (red_block_1 and red_block_2).");
  EXPECT_EQ(ask({}, R"([{"op": "QUERY", "ask": "colour", "about": "blue_cube"}])", play), "blue_cube is blue.");
  const std::string yes = ask({}, R"([{"op": "QUERY", "ask": "exists", "on": "Play_Table",
                                        "about": {"by": "type", "type": "cube", "colour": "blue"}}])", play);
  EXPECT_TRUE(starts_with(yes, "Yes: blue_cube")) << yes;
  const std::string no = ask({}, R"([{"op": "QUERY", "ask": "exists", "on": "Play_Table",
                                       "about": {"by": "type", "type": "cube", "colour": "white"}}])", play);
  EXPECT_TRUE(starts_with(no, "No, there is no white cube on Play_Table")) << no;
  const std::string on = ask({}, R"([{"op": "QUERY", "ask": "contents", "on": "Play_Table"}])", play);
  EXPECT_TRUE(starts_with(on, "On Play_Table: 2 blocks and 5 cubes")) << on;

  const auto site = load_genp("stand_and_cart.json");
  EXPECT_EQ(ask({}, R"([{"op": "QUERY", "ask": "size", "about": {"by": "type", "type": "beam"}}])", site),
            "The beams are 0.90 m long, 0.09 m wide and 0.045 m high (3: beam_1, beam_2 and beam_3).");
  EXPECT_EQ(ask({}, R"([{"op": "QUERY", "ask": "layers", "about": {"by": "task", "task": "WALL"}}])", site),
            "The wall on Build_Table has 2 courses of 3 bricks.");
  const std::string h = ask({}, R"([{"op": "QUERY", "ask": "height", "about": {"by": "task", "task": "STACK"},
                                      "on": "Tower_Stand"}])", site);
  EXPECT_TRUE(starts_with(h, "The tower on Tower_Stand stands 0.30 m high (3 blocks)")) << h;

  const auto narrow = load_genp("narrow_site.json");
  auto row = apply({}, R"([{"op": "LINEAR", "source": "Brick_Pallet", "target": "Small_Table", "count": 3}])", narrow);
  ASSERT_TRUE(row) << row.error().message();
  const std::string where = ask(*row, R"([{"op": "QUERY", "ask": "where"}])", narrow);
  EXPECT_NE(where.find("go on Small_Table"), std::string::npos) << where;
}

}  // namespace
}  // namespace mortar::plan
