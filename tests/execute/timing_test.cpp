// The timing (src/execute/timing.cpp): its repair rounds recompute the reachability passes only
// where their new caps can change them, so seeded random paths, capped and not, must come out the
// same to the bit as with the passes recomputed whole every round; and the limits hold between
// the knots, not only at them.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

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

// The largest share of its limit any axis's speed or acceleration reaches in a run, sampled
// `per` times in every interval (within an interval s̈ is constant and ṡ² linear in s), and
// where: "interval k at f, A<j> acceleration a".
double worst_share(const execute::Run& r, const AxisLimits& lim, int per, std::string& where) {
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < r.q.size(); ++k) {
    const double h = r.s[k + 1] - r.s[k], u = (r.sdot2[k + 1] - r.sdot2[k]) / (2.0 * h);
    for (int i = 0; i <= per; ++i) {
      const double f = static_cast<double>(i) / per;
      const double x = std::max(0.0, r.sdot2[k] + (r.sdot2[k + 1] - r.sdot2[k]) * f);
      Joints d1, d2;
      run_spline(r, k, r.s[k] + f * h, &d1, &d2);
      for (std::size_t j = 0; j < d1.size(); ++j) {
        const double a = std::abs(d1[j] * u + d2[j] * x), v = std::abs(d1[j]) * std::sqrt(x);
        for (auto [share, what] : {std::pair{a / lim.acceleration[j], "acceleration"}, {v / lim.speed[j], "speed"}}) {
          if (share <= worst) continue;
          worst = share;
          where = "interval " + std::to_string(k) + " of " + std::to_string(r.q.size() - 1) + " at " +
                  std::to_string(f) + ", A" + std::to_string(j + 1) + " " + what;
        }
      }
    }
  }
  return worst;
}

// The run ExecuteProperty found 0.55 % over A1's acceleration limit at 30 % (seed 20240917,
// random cell 7, the place of brick_1): between two of its knots, where the five points the
// check between knots looked at missed the peak of the acceleration.
TEST(Timing, TheLimitsHoldBetweenTheKnotsOfThePlantedRun) {
  std::ifstream in(std::string(MORTAR_SOURCE_DIR) + "/tests/data/timing_planted_cell7.json");
  ASSERT_TRUE(in) << "tests/data/timing_planted_cell7.json is missing";
  const nlohmann::json data = nlohmann::json::parse(in);
  std::vector<Joints> knots;
  for (const auto& row : data.at("knots")) {
    Joints q{};
    for (std::size_t j = 0; j < q.size(); ++j) q[j] = row.at(j).get<double>();
    knots.push_back(q);
  }
  const AxisLimits limits = scaled_limits(robot::robot_model(data.at("robot").get<std::string>()), data.at("speed").get<double>());
  const execute::Run run = time_run(knots, limits, data.at("t0").get<double>());
  ASSERT_EQ(run.q.size(), knots.size()) << "the planted knots are no longer a refined run";
  std::string where;
  const double worst = worst_share(run, limits, 400, where);
  EXPECT_LE(worst, 1.0 + 1e-9) << "the timed run reaches " << worst << " of a limit: " << where;
  EXPECT_GT(worst, 0.9) << "the run should still use most of a limit somewhere (" << where << ")";
}

// Seeded random paths, at both speeds: no limit exceeded between the knots either.
TEST(Timing, TheLimitsHoldBetweenTheKnotsOfRandomPaths) {
  std::mt19937 rng(20261226);
  const robot::RobotModel& model = robot::robot_model("kuka_kr60_3");
  for (int trial = 0; trial < 40; ++trial) {
    const AxisLimits limits = scaled_limits(model, trial % 2 == 0 ? 1.0 : 0.3);
    const execute::Run run = time_run(random_path(rng, 30 + 7 * trial), limits, 0.0);
    std::string where;
    const double worst = worst_share(run, limits, 200, where);
    ASSERT_LE(worst, 1.0 + 1e-9) << "trial " << trial << " reaches " << worst << " of a limit: " << where;
  }
}

}  // namespace
}  // namespace mortar::execute::internal
