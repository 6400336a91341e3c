// The timing's repair rounds recompute the reachability passes only where their new caps can
// change them (src/execute/timing.cpp); seeded random paths, capped and not, must come out the
// same to the bit as with the passes recomputed whole every round.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <random>

#include "mortar/robot/registry.hpp"
#include "timing.hpp"

namespace mortar::execute::internal {
namespace {

using robot::Joints;

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// A wandering joint path: runs of small steps with now and then a sharp turn or a long jump,
// so that the rounds slow intervals in several places at once.
std::vector<Joints> random_path(std::mt19937& rng, int knots) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Joints> path(1, Joints{});
  Joints dir{};
  for (int k = 1; k < knots; ++k) {
    if (k % 17 == 1) for (double& d : dir) d = u(rng) * 0.02;
    const double scale = k % 41 == 0 ? 6.0 : 1.0;
    Joints q = path.back();
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += scale * dir[j] + 0.002 * u(rng);
    path.push_back(q);
  }
  return path;
}

TEST(Timing, IncrementalRepairRoundsGiveTheWholePassesToTheBit) {
  std::mt19937 rng(20261225);
  const robot::RobotModel& model = robot::robot_model("kuka_kr60_3");
  std::size_t runs = 0, knots = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const std::vector<Joints> path = random_path(rng, 40 + 13 * trial);
    const AxisLimits limits = scaled_limits(model, trial % 3 == 0 ? 1.0 : 0.3);
    std::vector<Vec3> tcp;
    std::vector<TcpCap> caps;
    if (trial % 4 == 1) {  // a TCP cap over part of the path (the positions need only be distinct)
      for (std::size_t k = 0; k < path.size(); ++k) tcp.emplace_back(0.01 * static_cast<double>(k), 0.0, 0.0);
      caps.push_back({path.size() / 4, path.size() / 2, 0.05});
    }
    const execute::Run fast = time_run(path, limits, 1.0, tcp, caps, nullptr, /*incremental=*/true);
    const execute::Run whole = time_run(path, limits, 1.0, tcp, caps, nullptr, /*incremental=*/false);
    ASSERT_EQ(fast.sdot2.size(), whole.sdot2.size());
    for (std::size_t k = 0; k < fast.sdot2.size(); ++k) {
      ASSERT_TRUE(same_bits(fast.sdot2[k], whole.sdot2[k]) && same_bits(fast.t[k], whole.t[k]))
          << "trial " << trial << ", knot " << k << " of " << fast.sdot2.size() << ": sdot2 " << fast.sdot2[k]
          << " against " << whole.sdot2[k] << ", t " << fast.t[k] << " against " << whole.t[k];
    }
    ++runs;
    knots += fast.sdot2.size();
  }
  EXPECT_EQ(runs, 60u);
  EXPECT_GT(knots, 20000u);
}

}  // namespace
}  // namespace mortar::execute::internal
