// Verifies CONTINUE: a standing wall or tower is recognised from any of its objects (courses,
// run, pitch, bond), continued in its pattern from a supply, and its objects stay where they
// are; asking for more than the supply holds, or for less than stands, is refused in words.
#include <gtest/gtest.h>

#include "v2_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply_reachable;
using testing::load9;

const char* kWallBricks[] = {"brick_21", "brick_22", "brick_23", "brick_24",
                             "brick_25", "brick_26", "brick_27", "brick_28"};

TEST(Continue, OneMoreCourseOnTheStandingWall) {
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "brick_23", "add_layers": 1}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 4u);
  for (const char* b : kWallBricks) EXPECT_EQ(l->index_of(b), -1) << b;  // the wall stays
  // The new course lies on the second one, brick over brick (stack bond as it stands).
  const double top = s.find("brick_25")->box().top_z();
  for (const auto& p : l->placements) {
    EXPECT_TRUE(s.rests_on(p.object, "Brick_Pallet")) << p.object;
    EXPECT_NEAR(s.find(p.object)->box_at(p.X_W_to).bottom_z(), top, 1e-6) << p.object;
  }
  const Vec3 over = s.find("brick_25")->X_WO.translation();
  bool one_over = false;
  for (const auto& p : l->placements) one_over |= (p.X_W_to.translation() - over).head<2>().norm() < 1e-6;
  EXPECT_TRUE(one_over);
}

TEST(Continue, FinishToFourCoursesAndOneBrickLonger) {
  const auto s = load9("s2_partial_wall_tower.json");
  auto four = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "brick_21", "to_layers": 4}])", s);
  ASSERT_TRUE(four) << four.error().message();
  EXPECT_EQ(four->placements.size(), 8u);
  auto longer = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "brick_21", "add_count": 1}])", s);
  ASSERT_TRUE(longer) << longer.error().message();
  EXPECT_EQ(longer->placements.size(), 2u);  // one at the end of each course
}

TEST(Continue, TwoMoreBlocksOnTheTowerFromTheBin) {
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 2}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 2u);
  const Vec3 base = s.find("block_1")->X_WO.translation();
  for (const auto& p : l->placements) {
    EXPECT_TRUE(s.rests_on(p.object, "Block_Bin")) << p.object;
    EXPECT_NEAR((p.X_W_to.translation() - base).head<2>().norm(), 0.0, 1e-6);
  }
}

TEST(Continue, APlannedWallGrowsAsOneTask) {
  const auto s = load9("s4_pallet_high_table.json");
  auto a = apply_reachable({}, R"([{"op": "WALL", "target": "Table_B", "layers": 2, "per_layer": 3}])", s);
  ASSERT_TRUE(a) << a.error().message();
  auto b = apply_reachable(*a, R"([{"op": "CONTINUE", "structure": ")" + a->placements[0].object + R"(", "add_layers": 1}])", s);
  ASSERT_TRUE(b) << b.error().message();
  EXPECT_EQ(b->placements.size(), 9u);
  EXPECT_EQ(b->tasks.size(), 1u);
  EXPECT_NE(b->tasks[0].summary.find("3 courses"), std::string::npos) << b->tasks[0].summary;
}

TEST(Continue, MoreThanTheSupplyHoldsIsRefusedWithBothNumbers) {
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "brick_21", "add_layers": 4}])", s);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message().find("only 12 bricks"), std::string::npos) << l.error().message();
  EXPECT_NE(l.error().message().find("16"), std::string::npos) << l.error().message();
  auto t = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "block_2", "add_count": 6}])", s);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message().find("only 4 blocks"), std::string::npos) << t.error().message();
}

TEST(Continue, AShortTopCourseIsFinishedInItsBondBeforeAnyCourseGoesOnIt) {
  // yard_wip: five bricks a course, the second course only the first three (stack bond)
  const auto s = mortar::testing::load_data("scenes_gen9c/yard_wip.json");
  auto finish = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "wall_brick_1", "to_layers": 2}])", s);
  ASSERT_TRUE(finish) << finish.error().message();
  ASSERT_EQ(finish->placements.size(), 2u);
  // over the fourth and fifth bricks of the first course, on the second course's level
  for (const char* below : {"wall_brick_4", "wall_brick_5"}) {
    const Vec3 b = s.find(below)->X_WO.translation();
    bool over = false;
    for (const auto& p : finish->placements) {
      const Vec3 d = p.X_W_to.translation() - b;
      over |= d.head<2>().norm() < 1e-6 && std::abs(d.z() - 0.065) < 1e-6;
    }
    EXPECT_TRUE(over) << below;
  }
  auto three = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "wall_brick_1", "to_layers": 3}])", s);
  ASSERT_TRUE(three) << three.error().message();
  EXPECT_EQ(three->placements.size(), 7u);  // two to finish the second course, five for the third
}

TEST(Continue, LongerPastTheTablesEndIsRefusedByTheWallsLength) {
  const auto s = mortar::testing::load_data("scenes_gen9c/yard_wip.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "wall_brick_1", "add_count": 2}])", s);
  ASSERT_FALSE(l);
  // the length runs from the first course's start to the last end of either course (the bond shift counted)
  EXPECT_NE(l.error().message().find("1.57 m long"), std::string::npos) << l.error().message();
  EXPECT_NE(l.error().message().find("over the right edge"), std::string::npos) << l.error().message();
}

TEST(Continue, AHeightItAlreadyHasIsRefused) {
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "CONTINUE", "structure": "brick_21", "to_layers": 2}])", s);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message().find("already has 2 courses"), std::string::npos) << l.error().message();
}

}  // namespace
}  // namespace mortar::plan
