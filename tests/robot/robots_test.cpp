// Verifies the registry and every robot description in it: the names a scene may use, values
// that make sense (limits, speeds, accelerations, a home the arm reaches with the tool pointing
// down), and that the geometry built from the URDF chain puts the flange where the solver does.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "mortar/robot/geometry.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

TEST(Registry, KnowsThreeRobots) {
  EXPECT_EQ(known_robots(), (std::vector<std::string>{"abb_irb4600_60_205", "kuka_kr60_3", "ur10e"}));
  EXPECT_EQ(known_robots_text(), "\"abb_irb4600_60_205\", \"kuka_kr60_3\" or \"ur10e\"");
  EXPECT_EQ(find_robot("KUKA_KR60_3"), nullptr);  // names are exact, as in a scene file
  EXPECT_EQ(find_robot("ur10"), nullptr);
  try {
    robot_model("fanuc_m20");
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "\"fanuc_m20\" is not a robot mortar knows; use \"abb_irb4600_60_205\", "
                           "\"kuka_kr60_3\" or \"ur10e\"");
  }
}

TEST(Registry, LanguagesAndSolvers) {
  EXPECT_EQ(robot_model("kuka_kr60_3").description().language, "krl");
  EXPECT_EQ(robot_model("abb_irb4600_60_205").description().language, "rapid");
  EXPECT_EQ(robot_model("ur10e").description().language, "urscript");
  EXPECT_EQ(robot_model("abb_irb4600_60_205").solver(), Solver::kOpw);
  EXPECT_EQ(robot_model("ur10e").solver(), Solver::kUr);
}

class Description : public ::testing::TestWithParam<std::string> {
 protected:
  const RobotModel& model() const { return robot_model(GetParam()); }
};

TEST_P(Description, ValuesMakeSense) {
  const RobotDescription& d = model().description();
  EXPECT_EQ(d.model, GetParam());
  EXPECT_FALSE(d.title.empty());
  EXPECT_FALSE(d.sources.empty());
  EXPECT_GT(d.payload, 0.0);
  EXPECT_GT(d.max_tcp_speed, 0.0);
  EXPECT_FALSE(d.solids.empty());
  for (const AxisLimit& lim : d.limits) {
    EXPECT_LT(lim.min, lim.max);
    EXPECT_GT(lim.max_speed, 0.0);
    EXPECT_GT(lim.max_acceleration, 0.0);
  }
  for (const Solid& s : d.solids) {
    EXPECT_GE(s.frame, kBaseFrame);
    EXPECT_LT(s.frame, kFlangeFrame);  // the gripper alone lives in the flange frame
    EXPECT_FALSE(s.gripper);
  }
  for (const JointFrame& j : d.joints) EXPECT_NEAR(j.axis.norm(), 1.0, 1e-15);
}

TEST_P(Description, HomeIsReachableWithTheToolDown) {
  const RobotModel& m = model();
  EXPECT_TRUE(m.within_limits(m.home()));
  const Pose X_BF = m.flange_pose(m.home());
  EXPECT_LT((X_BF.linear().col(2) - Vec3(0, 0, -1)).norm(), 1e-12);
  EXPECT_TRUE(testing::contains(m.inverse(X_BF), m.home(), 1e-9));
  const Arm arm(m, Pose::Identity(), Pose::Identity());
  const auto again = arm.solve(X_BF, m.home());
  ASSERT_TRUE(again.has_value());
  EXPECT_LT(testing::max_abs_diff(*again, m.home()), 1e-9);
}

TEST_P(Description, GeometryFramesFollowTheSolver) {
  const RobotModel& m = model();
  const RobotGeometry g(m.description(), m.description().default_tool);
  EXPECT_EQ(g.model(), m.name());
  std::mt19937_64 rng(3);
  for (int n = 0; n < 1000; ++n) {
    const Joints q = testing::random_joints(rng, m, 0.0, 0.0);
    const Pose X = g.frames(q)[kFlangeFrame];
    ASSERT_LT(position_error(X, m.flange_pose(q)), 1e-12);
    ASSERT_LT((X.linear() - m.flange_pose(q).linear()).cwiseAbs().maxCoeff(), 1e-12);
  }
  bool gripper = false;
  for (const Solid& s : g.solids()) gripper = gripper || s.gripper;
  EXPECT_TRUE(gripper);
}

TEST_P(Description, UnreachablePoseIsExplained) {
  const RobotModel& m = model();
  const Arm arm(m, Pose::Identity(), Pose::Identity());
  const Pose far = make_pose(Vec3(m.reach() + 1.0, 0.0, 0.5), Vec3(0.0, kPi, 0.0));
  const auto got = arm.solve(far, m.home());
  ASSERT_FALSE(got.has_value());
  EXPECT_NE(got.error().message().find("beyond the arm's"), std::string::npos) << got.error().message();
  const auto problem = arm.reach_problem(far);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, ReachProblem::Kind::kTooFar);
  EXPECT_GT(problem->distance, 0.5);
}

INSTANTIATE_TEST_SUITE_P(EveryRobot, Description, ::testing::ValuesIn(known_robots()),
                         [](const auto& info) { return info.param; });

// The UR10e's joints turn ±360°: a target reached from a configuration past +180° keeps the
// joint there, never swinging back a whole turn.
TEST(Ur10e, NearestTurnNoWrapAroundFlip) {
  const RobotModel& m = robot_model("ur10e");
  const Arm arm(m, Pose::Identity(), Pose::Identity());
  Joints q = m.home();
  q[0] = deg_to_rad(200.0);
  q[5] = deg_to_rad(-270.0);
  Joints next = q;
  next[0] += deg_to_rad(2.0);
  next[5] += deg_to_rad(3.0);
  const auto got = arm.solve(m.flange_pose(next), q);
  ASSERT_TRUE(got.has_value());
  EXPECT_LT(testing::max_abs_diff(*got, next), 1e-9);
  // Every solution is counted with both turns of each ±360° joint.
  EXPECT_GE(m.inverse(m.flange_pose(next)).size(), 32u);
}

}  // namespace
}  // namespace mortar::robot
