// Verifies the paper's brick-wall conversation on the example scene of each robot beside the
// KR 60-3 (examples/scenes/brick_wall_abb.json, brick_wall_ur10e.json), through a whole session:
// both turns planned with 54 motions, every motion's joints within the robot's limits and
// reproducing its TCP pose by forward kinematics (1e-6 m, 1e-6 rad), the trajectory
// collision-checked, and the MuJoCo physics check with every brick standing as planned.
#include <gtest/gtest.h>

#include "../execute/exec_fixture.hpp"
#include "mortar/session/session.hpp"
#include "mortar/sim/simulate.hpp"

namespace mortar::sim {
namespace {

class RobotsWall : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(RobotsWall, PaperConversationPlansAndStands) {
  const auto& [file, model] = GetParam();
  session::Session s(execute::testing::load_example(file));
  ASSERT_EQ(s.scene().robot_model().name(), model);
  const robot::Arm arm = plan::make_arm(s.scene());
  for (const char* said : {"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks "
                           "per layer.",
                           "Move the wall 10cm backward."}) {
    SCOPED_TRACE(said);
    const session::Turn& t = s.say(said);
    ASSERT_EQ(t.status, session::Status::kOk) << t.message;
    const auto& motions = s.plan().motions;
    ASSERT_EQ(motions.size(), 54u);
    for (const plan::Motion& m : motions) {
      EXPECT_TRUE(arm.model().within_limits(m.joints)) << m.object;
      const Pose X = arm.tcp_pose(m.joints);
      EXPECT_LT(position_error(X, m.X_W_tcp), 1e-6) << m.object;
      EXPECT_LT(rotation_error(X, m.X_W_tcp), 1e-6) << m.object;
    }
    const execute::Trajectory& trajectory = s.plan().trajectory;
    ASSERT_FALSE(trajectory.empty());
    EXPECT_GT(trajectory.checked_samples, 1000u);
    for (const execute::Sample& sample : trajectory.sample(0.05)) {
      ASSERT_TRUE(arm.model().within_limits(sample.q, 1e-9)) << sample.t;
    }
    const auto r = simulate(s.scene(), s.plan().layout, trajectory);
    ASSERT_TRUE(r) << r.error().message();
    EXPECT_TRUE(r->ok) << r->message;
    EXPECT_EQ(r->objects.size(), 9u);
  }
}

INSTANTIATE_TEST_SUITE_P(NewRobots, RobotsWall,
                         ::testing::Values(std::pair<std::string, std::string>{"brick_wall_abb.json", "abb_irb4600_60_205"},
                                           std::pair<std::string, std::string>{"brick_wall_ur10e.json", "ur10e"}),
                         [](const auto& info) { return info.param.second; });

}  // namespace
}  // namespace mortar::sim
