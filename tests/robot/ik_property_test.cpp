// Verifies the closed-form IK of every registered robot by seeded random joints → FK → IK → FK
// round trips: every returned solution reproduces the pose (1e-7 m, 1e-7 rad), lies within
// limits, and the original configuration is among them (reference: each model's own FK, itself
// checked against KDL built from its URDF joint chain in kdl_agreement_test.cpp).
// MORTAR_PROPERTY_SAMPLES=<n> runs n samples in each loop per robot (defaults 10,000, 2,000 and
// 1,000); MORTAR_SEED=<s> seeds them all with s (tests/support/property.hpp).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <random>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

class IkProperty : public ::testing::TestWithParam<std::string> {
 protected:
  const RobotModel& model() const { return robot_model(GetParam()); }
};

// Where the original configuration is one of a continuum (or of two that merge), a seeded
// round trip cannot expect it back exactly: the OPW wrist at A5 ≈ 0 (tested on its own below);
// for the UR family also the stretched elbow and wrist 2 ≈ 0.
bool near_singular(const RobotModel& m, const Joints& q) {
  if (std::abs(std::sin(q[4])) < deg_to_rad(1.0)) return true;
  return m.solver() == Solver::kUr && std::abs(std::sin(q[2])) < deg_to_rad(0.5);
}

TEST_P(IkProperty, RandomRoundTrips) {
  const RobotModel& m = model();
  const int samples = testing::property_samples(10000);
  const std::uint64_t seed = testing::property_seed(20240601);
  std::mt19937_64 rng(seed);
  double worst_p = 0.0, worst_r = 0.0;
  long solutions = 0;
  int missing = 0, outside = 0, skipped = 0;
  for (int n = 0; n < samples; ++n) {
    const Joints q = testing::random_joints(rng, m, 0.0, deg_to_rad(1.0));
    const Pose X_BF = m.flange_pose(q);
    const auto sols = m.inverse(X_BF);
    solutions += static_cast<long>(sols.size());
    for (const Joints& s : sols) {
      const Pose X = m.flange_pose(s);
      worst_p = std::max(worst_p, position_error(X, X_BF));
      worst_r = std::max(worst_r, rotation_error(X, X_BF));
      if (!m.within_limits(s)) ++outside;
    }
    if (near_singular(m, q)) {
      ++skipped;
      continue;
    }
    if (!testing::contains(sols, q, 1e-6)) {
      ++missing;
      if (missing <= 5) {
        ADD_FAILURE() << testing::trace(seed, n, samples) << ": the original configuration "
                      << ::testing::PrintToString(q) << " is not among the " << sols.size() << " solutions";
      }
    }
  }
  std::printf("%s: %d samples, %ld solutions (%.1f per pose), worst %.2e m, %.2e rad, %d near a singularity\n",
              m.name().c_str(), samples, solutions, static_cast<double>(solutions) / samples, worst_p, worst_r,
              skipped);
  EXPECT_LT(worst_p, 1e-7);
  EXPECT_LT(worst_r, 1e-7);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(outside, 0);
}

// Arm::solve from a seed near the original configuration gives it back: the nearest solution,
// never another branch, never a whole turn away (the UR's ±360° joints have two turns of every
// angle within their limits).
TEST_P(IkProperty, NearestToThePreviousConfiguration) {
  const RobotModel& m = model();
  const Arm arm(m, Pose::Identity(), Pose::Identity());
  const int samples = testing::property_samples(2000);
  const std::uint64_t seed = testing::property_seed(7);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.01);
  int wrong = 0;
  for (int n = 0; n < samples; ++n) {
    const Joints q = testing::random_joints(rng, m, 0.05, deg_to_rad(5.0));
    // Near a singularity (stretched elbow, wrist centre near the base axis) two solutions come
    // close, and the seed's noise may rightly prefer the other one.
    bool ambiguous = false;
    for (const Joints& s : m.inverse(m.flange_pose(q))) {
      const double d = testing::max_abs_diff(s, q);
      ambiguous = ambiguous || (d > 1e-6 && d < 0.1);
    }
    if (ambiguous) continue;
    Joints start = q;
    for (double& v : start) v += noise(rng);
    const auto got = arm.solve(m.flange_pose(q), start);
    ASSERT_TRUE(got.has_value()) << testing::trace(seed, n, samples);
    if (testing::max_abs_diff(*got, q) > 1e-6 && ++wrong <= 5) {
      ADD_FAILURE() << testing::trace(seed, n, samples) << ": solve gave a configuration "
                    << testing::max_abs_diff(*got, q) << " rad from the original " << ::testing::PrintToString(q) << ": "
                    << ::testing::PrintToString(*got);
    }
  }
  EXPECT_EQ(wrong, 0);
}

TEST_P(IkProperty, SingularWristRoundTrips) {
  const RobotModel& m = model();
  const int samples = testing::property_samples(1000);
  const std::uint64_t seed = testing::property_seed(99);
  std::mt19937_64 rng(seed);
  for (int n = 0; n < samples; ++n) {
    Joints q = testing::random_joints(rng, m, 0.0, 0.0);
    q[4] = 0.0;
    const Pose X_BF = m.flange_pose(q);
    const auto sols = m.inverse(X_BF);
    ASSERT_FALSE(sols.empty()) << testing::trace(seed, n, samples);
    for (const Joints& s : sols) {
      const Pose X = m.flange_pose(s);
      ASSERT_LT(position_error(X, X_BF), 1e-7) << testing::trace(seed, n, samples);
      ASSERT_LT(rotation_error(X, X_BF), 1e-7) << testing::trace(seed, n, samples);
    }
    if (m.solver() != Solver::kOpw) continue;
    bool found = false;
    for (const Joints& s : sols) {
      bool arm_same = std::abs(s[4]) < 1e-9;
      for (int i = 0; i < 3; ++i) arm_same = arm_same && std::abs(s[i] - q[i]) < 1e-6;
      found = found || (arm_same && std::abs(wrap_angle(s[3] + s[5] - q[3] - q[5])) < 1e-6);
    }
    ASSERT_TRUE(found) << testing::trace(seed, n, samples) << ": no solution keeps A1–A3 and A4 + A6 of "
                       << ::testing::PrintToString(q);
  }
}

INSTANTIATE_TEST_SUITE_P(EveryRobot, IkProperty, ::testing::ValuesIn(known_robots()),
                         [](const auto& info) { return info.param; });

}  // namespace
}  // namespace mortar::robot
