// Verifies the closed-form IK by seeded random joints → FK → IK → FK round trips: every returned
// solution reproduces the pose (1e-7 m, 1e-7 rad), lies within limits, and the original
// configuration is among them (reference: the model's own FK, itself checked against KDL).
// MORTAR_PROPERTY_SAMPLES=<n> runs n samples (default 10,000).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

TEST(IkProperty, RandomRoundTrips) {
  const RobotModel& kr = robot_model("kuka_kr60_3");
  const int samples = testing::property_samples(10000);
  std::mt19937_64 rng(20240601);
  double worst_p = 0.0, worst_r = 0.0;
  long solutions = 0;
  int missing = 0, outside = 0;
  for (int n = 0; n < samples; ++n) {
    // |A5| ≥ 1°: at the singular wrist only A4 + A6 is determined (tested in kinematics_test).
    const Joints q = testing::random_joints(rng, kr, 0.0, deg_to_rad(1.0));
    const Pose X_BF = kr.flange_pose(q);
    const auto sols = kr.inverse(X_BF);
    solutions += static_cast<long>(sols.size());
    for (const Joints& s : sols) {
      const Pose X = kr.flange_pose(s);
      worst_p = std::max(worst_p, position_error(X, X_BF));
      worst_r = std::max(worst_r, rotation_error(X, X_BF));
      if (!kr.within_limits(s)) ++outside;
    }
    if (!testing::contains(sols, q, 1e-6)) {
      ++missing;
      if (missing <= 5) {
        ADD_FAILURE() << "sample " << n << ": original configuration not among " << sols.size()
                      << " solutions";
      }
    }
  }
  std::printf("%d samples, %ld solutions (%.1f per pose), worst %.2e m, %.2e rad\n", samples,
              solutions, static_cast<double>(solutions) / samples, worst_p, worst_r);
  EXPECT_LT(worst_p, 1e-7);
  EXPECT_LT(worst_r, 1e-7);
  EXPECT_EQ(missing, 0);
  EXPECT_EQ(outside, 0);
}

TEST(IkProperty, SingularWristRoundTrips) {
  const RobotModel& kr = robot_model("kuka_kr60_3");
  const int samples = std::max(1, testing::property_samples(10000) / 10);
  std::mt19937_64 rng(99);
  for (int n = 0; n < samples; ++n) {
    Joints q = testing::random_joints(rng, kr, 0.0, 0.0);
    q[4] = 0.0;
    const Pose X_BF = kr.flange_pose(q);
    const auto sols = kr.inverse(X_BF);
    bool found = false;
    for (const Joints& s : sols) {
      const Pose X = kr.flange_pose(s);
      ASSERT_LT(position_error(X, X_BF), 1e-7);
      ASSERT_LT(rotation_error(X, X_BF), 1e-7);
      bool arm_same = std::abs(s[4]) < 1e-9;
      for (int i = 0; i < 3; ++i) arm_same = arm_same && std::abs(s[i] - q[i]) < 1e-6;
      found = found || (arm_same && std::abs(wrap_angle(s[3] + s[5] - q[3] - q[5])) < 1e-6);
    }
    ASSERT_TRUE(found) << "sample " << n;
  }
}

}  // namespace
}  // namespace mortar::robot
