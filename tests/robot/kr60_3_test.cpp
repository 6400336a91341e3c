// Verifies the KR 60-3 model data and forward kinematics against the figures and the two sanity
// points of the shared spec KUKA_KR60_3.md (datasheet reach, limits, flange positions).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

using testing::deg;

const RobotModel& kr() { return robot_model("kuka_kr60_3"); }

std::string text(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.4f, %.4f, %.4f) m", p.x(), p.y(), p.z());
  return buf;
}

// The wrist point (where A4, A5 and A6 meet): the flange moved back along its z by the spec's
// fixed 0.170 m flange segment (the URDF table), so no model constant is read here.
Vec3 wrist_point(const Joints& q) {
  const Pose X_BF = kr().flange_pose(q);
  return X_BF.translation() - 0.170 * X_BF.linear().col(2);
}

// The model's parameters checked in another form than the source writes them: the figures they
// must reproduce through forward kinematics, each a different sum of them (datasheet reach to the
// wrist point, the spec's wrist and flange positions, the direction A1 turns).
TEST(Kr60_3, ParametersReproduceTheDatasheetFigures) {
  EXPECT_EQ(kr().name(), "kuka_kr60_3");
  // All axes 0: the arm stretched forward; home: upper arm up, forearm forward, flange down.
  EXPECT_LT((wrist_point(deg(0, 0, 0, 0, 0, 0)) - Vec3(2.020, 0.0, 0.960)).norm(), 1e-9)
      << "wrist point at all axes 0: " << text(wrist_point(deg(0, 0, 0, 0, 0, 0))) << ", the spec's (2.020, 0, 0.960) m";
  EXPECT_LT((wrist_point(deg(0, -90, 90, 0, 90, 0)) - Vec3(1.170, 0.0, 1.810)).norm(), 1e-9)
      << "wrist point at home: " << text(wrist_point(deg(0, -90, 90, 0, 90, 0))) << ", the spec's (1.170, 0, 1.810) m";
  // A1 turns about −z (KUKA): +90° swings the stretched arm from base +x to base −y.
  const Vec3 p_a1 = kr().flange_pose(deg(90, 0, 0, 0, 0, 0)).translation();
  EXPECT_LT((p_a1 - Vec3(0.0, -2.190, 0.960)).norm(), 1e-9) << "flange at A1 = 90°: " << text(p_a1);
  // The datasheet's reach, 2033 mm: the farthest the wrist point gets from the A1 axis, found by
  // searching A2 and A3 (a 1° grid, then a 0.01° grid around the best).
  auto horizontal = [](double a2, double a3) {
    const Vec3 w = wrist_point(deg(0, a2, a3, 0, 0, 0));
    return std::hypot(w.x(), w.y());
  };
  double best = 0.0, best_a2 = 0.0, best_a3 = 0.0;
  auto consider = [&](double a2, double a3) {
    if (const double r = horizontal(a2, a3); r > best) {
      best = r;
      best_a2 = a2;
      best_a3 = a3;
    }
  };
  for (double a2 = -135; a2 <= 35; a2 += 1.0) {
    for (double a3 = -120; a3 <= 158; a3 += 1.0) {
      consider(a2, a3);
    }
  }
  const double c2 = best_a2, c3 = best_a3;
  for (double a2 = c2 - 1; a2 <= c2 + 1; a2 += 0.01) {
    for (double a3 = c3 - 1; a3 <= c3 + 1; a3 += 0.01) {
      consider(a2, a3);
    }
  }
  EXPECT_NEAR(best, 2.033, 0.0005) << "farthest wrist point at A2 " << best_a2 << "°, A3 " << best_a3 << "°";
  // The stretched arm (A3 ≈ 10.03°, where the 145 mm A3–A4 offset lines up with the upper arm).
  EXPECT_NEAR(best_a3, 10.03, 0.02);
}

TEST(Kr60_3, LimitsFromTheDatasheet) {
  const double expected[kAxes][3] = {{-185, 185, 128}, {-135, 35, 102},  {-120, 158, 128},
                                     {-350, 350, 260}, {-119, 119, 245}, {-350, 350, 322}};
  for (int i = 0; i < kAxes; ++i) {
    SCOPED_TRACE("A" + std::to_string(i + 1));
    EXPECT_NEAR(kr().limits()[i].min, deg_to_rad(expected[i][0]), 1e-12);
    EXPECT_NEAR(kr().limits()[i].max, deg_to_rad(expected[i][1]), 1e-12);
    EXPECT_NEAR(kr().limits()[i].max_speed, deg_to_rad(expected[i][2]), 1e-12);
  }
}

TEST(Kr60_3, ReachMatchesTheDatasheet) {
  EXPECT_NEAR(kr().reach(), 2.033, 0.001);  // datasheet: 2033 mm to the wrist point
}

TEST(Kr60_3, AllAxesZero) {
  const Pose X_BF = kr().flange_pose({0, 0, 0, 0, 0, 0});
  EXPECT_LT((X_BF.translation() - Vec3(2.190, 0.0, 0.960)).norm(), 1e-12)
      << "flange at all axes 0: " << text(X_BF.translation()) << ", the spec's (2.190, 0, 0.960) m";
  EXPECT_LT((X_BF.linear().col(2) - Vec3::UnitX()).norm(), 1e-12);  // flange z along world +x
}

TEST(Kr60_3, Home) {
  EXPECT_LT(testing::max_abs_diff(robot_model("kuka_kr60_3").home(), deg(0, -90, 90, 0, 90, 0)), 1e-15);
  const Pose X_BF = kr().flange_pose(robot_model("kuka_kr60_3").home());
  EXPECT_LT((X_BF.translation() - Vec3(1.170, 0.0, 1.640)).norm(), 1e-12)
      << "flange at home: " << text(X_BF.translation()) << ", the spec's (1.170, 0, 1.640) m";
  EXPECT_LT((X_BF.linear().col(2) - Vec3(0, 0, -1)).norm(), 1e-12);  // flange z pointing down
}

TEST(Kr60_3, HomeIsWithinLimitsAndSolvable) {
  EXPECT_TRUE(kr().within_limits(robot_model("kuka_kr60_3").home()));
  const auto sols = kr().inverse(kr().flange_pose(robot_model("kuka_kr60_3").home()));
  EXPECT_TRUE(testing::contains(sols, robot_model("kuka_kr60_3").home(), 1e-9));
}

}  // namespace
}  // namespace mortar::robot
