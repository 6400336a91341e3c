// Verifies the robot geometry description: its joint chain agrees with RobotModel's forward
// kinematics (the spec's URDF table against the OPW model), the gripper ends kPadGap short of the
// scene's TCP, and to_json() lists every solid.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "mortar/robot/geometry.hpp"
#include "mortar/robot/registry.hpp"

namespace mortar::robot {
namespace {

TEST(RobotGeometry, FlangeFrameAgreesWithForwardKinematics) {
  const auto& model = robot_model("kuka_kr60_3");
  const auto g = RobotGeometry(robot_model("kuka_kr60_3").description(), make_pose(Vec3(0, 0, 0.2)));
  std::mt19937 rng(7);
  for (int n = 0; n < 2000; ++n) {
    Joints q{};
    for (std::size_t j = 0; j < 6; ++j) {
      std::uniform_real_distribution<double> u(model.limits()[j].min, model.limits()[j].max);
      q[j] = u(rng);
    }
    const Pose a = g.frames(q)[kFlangeFrame], b = model.flange_pose(q);
    ASSERT_LT(position_error(a, b), 1e-9);
    ASSERT_LT(rotation_error(a, b), 1e-9);
  }
}

TEST(RobotGeometry, SanityPointsOfTheSpec) {
  const auto g = RobotGeometry(robot_model("kuka_kr60_3").description(), make_pose(Vec3(0, 0, 0.2)));
  const Pose zero = g.frames(Joints{})[kFlangeFrame];
  EXPECT_LT((zero.translation() - Vec3(2.190, 0, 0.960)).norm(), 1e-9);
  const Pose home_flange = g.frames(robot_model("kuka_kr60_3").home())[kFlangeFrame];
  EXPECT_LT((home_flange.translation() - Vec3(1.170, 0, 1.640)).norm(), 1e-9);
  EXPECT_LT((home_flange.linear() * Vec3::UnitZ() - Vec3(0, 0, -1)).norm(), 1e-9);
}

TEST(RobotGeometry, GripperFillsTheToolLengthShortOfTheTcp) {
  const auto g = RobotGeometry(robot_model("kuka_kr60_3").description(), make_pose(Vec3(0, 0, 0.2)));
  double lowest = 0;
  int gripper = 0;
  for (const Solid& s : g.solids()) {
    if (!s.gripper) continue;
    ++gripper;
    EXPECT_EQ(s.frame, kFlangeFrame);
    lowest = std::max(lowest, s.X_LS.translation().z() + s.size.z() / 2);
  }
  EXPECT_EQ(gripper, 3);
  EXPECT_NEAR(lowest, 0.2 - RobotGeometry::kPadGap, 1e-12);
}

TEST(RobotGeometry, JsonListsFramesAndSolids) {
  const auto g = RobotGeometry(robot_model("kuka_kr60_3").description(), make_pose(Vec3(0, 0, 0.2)));
  const auto j = g.to_json();
  EXPECT_EQ(j["model"], "kuka_kr60_3");
  EXPECT_EQ(j["frames"].size(), 8u);
  EXPECT_EQ(j["solids"].size(), g.solids().size());
  for (const auto& s : j["solids"]) {
    EXPECT_TRUE(s.contains("pose"));
    EXPECT_TRUE(s.contains(s["shape"] == "box" ? "size" : "radius"));
  }
}

}  // namespace
}  // namespace mortar::robot
