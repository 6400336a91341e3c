// Verifies the KR 60-3 model data and forward kinematics against the figures and the two sanity
// points of the shared spec KUKA_KR60_3.md (datasheet reach, limits, flange positions).
#include <gtest/gtest.h>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

using testing::deg;

const RobotModel& kr() { return robot_model("kuka_kr60_3"); }

TEST(Kr60_3, NameAndParameters) {
  EXPECT_EQ(kr().name(), "kuka_kr60_3");
  const OpwParameters& p = kr().opw();
  EXPECT_DOUBLE_EQ(p.a1, 0.350);
  EXPECT_DOUBLE_EQ(p.a2, -0.145);
  EXPECT_DOUBLE_EQ(p.b, 0.0);
  EXPECT_DOUBLE_EQ(p.c1, 0.815);
  EXPECT_DOUBLE_EQ(p.c2, 0.850);
  EXPECT_DOUBLE_EQ(p.c3, 0.820);
  EXPECT_DOUBLE_EQ(p.c4, 0.170);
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
  EXPECT_LT((X_BF.translation() - Vec3(2.190, 0.0, 0.960)).norm(), 1e-12);
  EXPECT_LT((X_BF.linear().col(2) - Vec3::UnitX()).norm(), 1e-12);  // flange z along world +x
}

TEST(Kr60_3, Home) {
  EXPECT_LT(testing::max_abs_diff(robot_model("kuka_kr60_3").home(), deg(0, -90, 90, 0, 90, 0)), 1e-15);
  const Pose X_BF = kr().flange_pose(robot_model("kuka_kr60_3").home());
  EXPECT_LT((X_BF.translation() - Vec3(1.170, 0.0, 1.640)).norm(), 1e-12);
  EXPECT_LT((X_BF.linear().col(2) - Vec3(0, 0, -1)).norm(), 1e-12);  // flange z pointing down
}

TEST(Kr60_3, HomeIsWithinLimitsAndSolvable) {
  EXPECT_TRUE(kr().within_limits(robot_model("kuka_kr60_3").home()));
  const auto sols = kr().inverse(kr().flange_pose(robot_model("kuka_kr60_3").home()));
  EXPECT_TRUE(testing::contains(sols, robot_model("kuka_kr60_3").home(), 1e-9));
}

}  // namespace
}  // namespace mortar::robot
