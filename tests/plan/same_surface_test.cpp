// Verifies rearranging objects on the table they stand on (CONTRACT §2 "Where objects come
// from and go"): towers keep their bottom object where it stands, lines, grids and walls are
// laid into the free space in an order that works, and what cannot be done is refused.
#include <gtest/gtest.h>

#include "v2_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply_reachable;
using testing::load9;
using testing::placement_of;

TEST(SameSurface, TowerOfNamedCubesKeepsItsBottomCubeWhereItStands) {
  const auto s = load9("s1_bench_cubes.json");
  auto l = apply_reachable({}, R"([{"op": "STACK", "source": "Bench", "target": "Bench",
                                    "objects": ["red_cube", "blue_cube", "white_cube"]}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 2u);  // red stays
  EXPECT_EQ(l->index_of("red_cube"), -1);
  const Vec3 red = s.find("red_cube")->X_WO.translation();
  const Vec3 blue = placement_of(*l, "blue_cube")->X_W_to.translation();
  const Vec3 white = placement_of(*l, "white_cube")->X_W_to.translation();
  EXPECT_NEAR((blue - red).head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(blue.z() - red.z(), 0.06, 1e-9);
  EXPECT_NEAR(white.z() - red.z(), 0.12, 1e-9);
}

TEST(SameSurface, TowerWithAStatedPlaceMovesEveryObject) {
  const auto s = load9("s5_robot_reversed.json");
  auto l = apply_reachable({}, R"([{"op": "STACK", "source": "Layout_Table", "target": "Layout_Table", "count": 3,
                                    "position": {"x": {"edge": "center"}, "y": {"edge": "center"}}}])", s);
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 3u);
}

TEST(SameSurface, LineOfAllCubesAlongTheFrontEdge) {
  const auto s = load9("s1_bench_cubes.json");
  auto l = apply_reachable({}, R"([{"op": "LINEAR", "source": "Bench", "target": "Bench", "count": 8,
                                    "spacing": "gap", "gap_m": 0.05, "position": {"y": {"edge": "front", "offset_m": 0}}}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 8u);
  const auto e = testing::extent_on(*l, s, "Bench");
  EXPECT_NEAR(e[2], -0.35, 0.002);  // flush with the front edge
  EXPECT_NEAR(e[1] - e[0], 8 * 0.06 + 7 * 0.05, 1e-6);
}

TEST(SameSurface, GridAndWallOfTheCubesOnTheirOwnBench) {
  const auto s = load9("s1_bench_cubes.json");
  auto g = apply_reachable({}, R"([{"op": "GRID", "source": "Bench", "target": "Bench", "rows": 2, "columns": 4,
                                    "anchor": "front_side"}])", s);
  ASSERT_TRUE(g) << g.error().message();
  EXPECT_EQ(g->placements.size(), 8u);
  auto w = apply_reachable({}, R"([{"op": "WALL", "source": "Bench", "target": "Bench", "layers": 2, "per_layer": 4}])", s);
  ASSERT_TRUE(w) << w.error().message();
  EXPECT_EQ(w->placements.size(), 8u);
}

TEST(SameSurface, ObjectsWhereTheLayoutGoesMoveThemselvesFirst) {
  // A row in the back-left corner, where the cubes stand: each slot is free when filled.
  const auto s = load9("s1_bench_cubes.json");
  auto l = apply_reachable({}, R"([{"op": "LINEAR", "source": "Bench", "target": "Bench", "count": 8,
                                    "spacing": "touching", "position": {"x": {"edge": "left"}, "y": {"edge": "back"}}}])", s);
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 8u);
}

TEST(SameSurface, TooManyForTheSurfaceIsRefusedWithTheCount) {
  const auto s = load9("s1_bench_cubes.json");
  auto l = apply_reachable({}, R"([{"op": "GRID", "source": "Bench", "target": "Bench", "rows": 3, "columns": 3}])", s);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message().find("only 8 cubes"), std::string::npos) << l.error().message();
}

TEST(SameSurface, SortingByColourToTheRightHalfLeavesTheOthers) {
  const auto s = load9("s1_bench_cubes.json");
  auto l = apply_reachable({}, R"([{"op": "PLACE", "objects": ["green_cube", "blue_cube", "purple_cube"],
                                    "target": "Bench", "anchor": "right_side"}])", s);
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 3u);
  EXPECT_EQ(l->index_of("white_cube"), -1);
}

}  // namespace
}  // namespace mortar::plan
