// Seeded property test of the clearance map (src/execute/clearance_map.hpp): random obstacle
// boxes appear and leave while random boxes are queried; every bound must be at most the true
// distance to the obstacles there now, and no looser than the cubes' size allows against every
// obstacle ever known. A map not told of an obstacle must be caught answering above the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "clearance_map.hpp"

namespace mortar::execute::internal {
namespace {

constexpr double kCell = 0.04, kCap = 0.4;

AlignedBox random_box(std::mt19937& rng, double half_extent, double max_side) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 centre = Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 2.0 * half_extent;
  const Vec3 half = Vec3(u(rng), u(rng), u(rng)) * max_side / 2.0 + Vec3::Constant(0.001);
  return {centre - half, centre + half};
}

double nearest(const AlignedBox& b, const std::vector<AlignedBox>& obstacles) {
  double d = std::numeric_limits<double>::infinity();
  for (const AlignedBox& o : obstacles) d = std::min(d, box_gap(b, o));
  return d;
}

struct Tally {
  std::size_t queries = 0, above_truth = 0, too_loose = 0, useful = 0;
};

// Random queries against `map`: `now` are the obstacles there, `ever` all it may have been told of.
void probe(std::mt19937& rng, ClearanceMap& map, const std::vector<AlignedBox>& now, const std::vector<AlignedBox>& ever,
           int count, Tally& t) {
  for (int k = 0; k < count; ++k) {
    const AlignedBox b = random_box(rng, 1.5, k % 3 == 0 ? 0.8 : 0.15);  // inside the grid
    // Every other query gives up at 10 cm (as the collision checks ask): 0 or a true bound.
    const double enough = k % 2 == 0 ? 0.0 : 0.1;
    const double bound = map.lower_bound(b, enough);
    const double truth = nearest(b, now);
    ++t.queries;
    if (bound > truth) ++t.above_truth;
    // The cubes a box covers reach at most one cube's side beyond it on each axis.
    const double tight = std::min(kCap, nearest(b, ever)) - std::sqrt(3.0) * kCell - 1e-5;
    if (bound < tight && (enough == 0.0 || bound > 0.0)) ++t.too_loose;
    if (bound > 0.1) ++t.useful;
  }
}

TEST(ClearanceMap, NeverAboveTheTrueDistanceAndAsTightAsItsCubes) {
  std::mt19937 rng(20261225);
  std::vector<AlignedBox> now, ever;
  ClearanceMap map({Vec3::Constant(-2.0), Vec3::Constant(2.0)}, kCell, kCap,
                   [&](const AlignedBox&, std::vector<AlignedBox>& out) { out.insert(out.end(), now.begin(), now.end()); });
  for (int k = 0; k < 25; ++k) now.push_back(random_box(rng, 1.5, 0.3));
  ever = now;
  Tally t;
  for (int round = 0; round < 40; ++round) {
    probe(rng, map, now, ever, 50, t);
    if (round % 2 == 0) {  // an obstacle appears: the map is told
      now.push_back(random_box(rng, 1.5, 0.3));
      ever.push_back(now.back());
      map.add(now.back());
    } else if (!now.empty()) {  // one leaves: the map is not told (its bound only gets looser)
      now.erase(now.begin() + static_cast<long>(rng() % now.size()));
    }
  }
  EXPECT_EQ(t.above_truth, 0u) << "of " << t.queries << " queries";
  EXPECT_EQ(t.too_loose, 0u) << "of " << t.queries << " queries";
  EXPECT_GT(t.useful, t.queries / 10) << "bounds above 10 cm: the map must answer in the open";
  // A box that leaves the grid has no bound.
  EXPECT_EQ(map.lower_bound({Vec3(2.2, 0, 0), Vec3(2.5, 0.1, 0.1)}, 0.0), 0.0);
}

// The checker above catches a map that misses an obstacle (it was not told of it).
TEST(ClearanceMap, AMapNotToldOfAnObstacleIsCaught) {
  std::mt19937 rng(7);
  std::vector<AlignedBox> now;
  ClearanceMap map({Vec3::Constant(-2.0), Vec3::Constant(2.0)}, kCell, kCap,
                   [&](const AlignedBox&, std::vector<AlignedBox>& out) { out.insert(out.end(), now.begin(), now.end()); });
  for (int k = 0; k < 5; ++k) now.push_back(random_box(rng, 1.5, 0.3));
  Tally before;
  probe(rng, map, now, now, 2000, before);  // builds the blocks
  ASSERT_EQ(before.above_truth, 0u);
  for (int k = 0; k < 20; ++k) now.push_back(random_box(rng, 1.5, 0.3));  // not told
  Tally after;
  probe(rng, map, now, now, 2000, after);
  EXPECT_GT(after.above_truth, 0u) << "the planted miss went unnoticed";
}

}  // namespace
}  // namespace mortar::execute::internal
