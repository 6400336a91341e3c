// Verifies the broad phase of scene checks against the brute force it replaces: on random boxes
// (fixed seed) every pair that touches is among the neighbours the grid returns; a huge box and
// absurd coordinates are handled without overflow.
#include "mortar/core/box_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace mortar {
namespace {

TEST(BoxGrid, FindsEveryTouchingPairTheBruteForceFinds) {
  std::mt19937 rng(10);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), size(0.02, 0.6), yaw(-3.2, 3.2);
  std::vector<Box> boxes;
  for (int i = 0; i < 400; ++i) {
    Box b;
    b.X_WB = make_pose(Vec3(pos(rng), pos(rng), pos(rng) / 3), Vec3(0, 0, yaw(rng)));
    b.size = Vec3(size(rng), size(rng), size(rng));
    boxes.push_back(b);
  }
  Box slab;
  slab.size = Vec3(40, 40, 0.1);
  boxes.push_back(slab);
  const BoxGrid grid(boxes);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto near = grid.near(i);
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
    EXPECT_EQ(std::count(near.begin(), near.end(), i), 0);
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      if (k == i || !boxes_overlap(boxes[i], boxes[k], -0.005)) continue;
      EXPECT_TRUE(std::binary_search(near.begin(), near.end(), k)) << i << " touches " << k;
    }
  }
}

TEST(BoxGrid, AbsurdCoordinatesDoNotOverflow) {
  std::vector<Box> boxes(3);
  boxes[0].X_WB.translation() = Vec3(1e300, -1e300, 0);
  boxes[0].size = Vec3(0.1, 0.1, 0.1);
  boxes[1].size = Vec3(1e10, 0.1, 0.1);
  boxes[2].size = Vec3(0.1, 0.1, 0.1);
  const BoxGrid grid(boxes);
  const auto near = grid.near(2);
  EXPECT_TRUE(std::binary_search(near.begin(), near.end(), 1u));
}

}  // namespace
}  // namespace mortar
