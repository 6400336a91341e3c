// Verifies inverse kinematics behaviour (turn variants, limit filtering, solution choice, the
// singular wrist, base/tool composition, reach problems and their messages) against forward
// kinematics and hand-worked geometry of the KR 60-3 in the shared spec.
#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_util.hpp"

namespace mortar::robot {
namespace {

using testing::contains;
using testing::deg;
using testing::max_abs_diff;

const RobotModel& kr() { return robot_model("kuka_kr60_3"); }
constexpr double kTurn = 2 * kPi;

void expect_all_reach(const std::vector<Joints>& sols, const Pose& X_BF) {
  for (const Joints& s : sols) {
    const Pose X = kr().flange_pose(s);
    EXPECT_LT(position_error(X, X_BF), 1e-9);
    EXPECT_LT(rotation_error(X, X_BF), 1e-9);
  }
}

TEST(Inverse, TurnVariantsOfA4AndA6) {
  const Joints q = deg(10, -60, 80, 30, 45, -20);
  const auto sols = kr().inverse(kr().flange_pose(q));
  expect_all_reach(sols, kr().flange_pose(q));
  Joints v = q;
  EXPECT_TRUE(contains(sols, v, 1e-9));
  v[3] -= kTurn;  // A4 = −330°
  EXPECT_TRUE(contains(sols, v, 1e-9));
  v[5] += kTurn;  // A4 = −330°, A6 = 340°
  EXPECT_TRUE(contains(sols, v, 1e-9));
  v[3] = q[3];  // A6 = 340°
  EXPECT_TRUE(contains(sols, v, 1e-9));
  Joints a1 = q;
  a1[0] += kTurn;  // A1 = 370° is outside ±185°
  EXPECT_FALSE(contains(sols, a1, 1e-9));
}

TEST(Inverse, TurnVariantOfA1WhereItsRangeAllows) {
  const Joints q = deg(178, -60, 80, 5, 45, 5);  // A1 −182° is within ±185° too
  const auto sols = kr().inverse(kr().flange_pose(q));
  Joints v = q;
  v[0] -= kTurn;
  EXPECT_TRUE(contains(sols, q, 1e-9));
  EXPECT_TRUE(contains(sols, v, 1e-9));
  // A4 = 5° and A6 = 5°: ±360° leaves ±350°, so no such variants.
  Joints w = q;
  w[3] -= kTurn;
  EXPECT_FALSE(contains(sols, w, 1e-9));
}

TEST(Inverse, EveryVariantWithinLimitsIsPresent) {
  std::mt19937_64 rng(7);
  for (int n = 0; n < 200; ++n) {
    const Joints q = testing::random_joints(rng, kr(), 0.01, deg_to_rad(1.0));
    const auto sols = kr().inverse(kr().flange_pose(q));
    for (const Joints& s : sols) {
      for (int i = 0; i < kAxes; ++i) {
        for (double turn : {-kTurn, kTurn}) {
          Joints v = s;
          v[i] += turn;
          if (kr().within_limits(v)) {
            EXPECT_TRUE(contains(sols, v, 1e-9));
          }
        }
      }
    }
  }
}

TEST(Inverse, FiltersJointLimits) {
  // A pose whose unlimited solutions include some that break a limit.
  const Pose X_BF = kr().flange_pose(deg(20, -100, 120, 40, 60, 10));
  const auto all = kr().inverse_unlimited(X_BF);
  const auto within = kr().inverse(X_BF);
  ASSERT_EQ(all.size(), 8u);
  expect_all_reach(all, X_BF);
  int outside = 0;
  for (const Joints& s : all) {
    for (int i = 0; i < kAxes; ++i) EXPECT_LE(std::abs(s[i]), kPi + 1e-12);  // wrapped
    Joints probe = s;
    bool any_variant = false;
    for (const Joints& w : within) {
      bool same = true;
      for (int i = 0; i < kAxes; ++i) same = same && std::abs(wrap_angle(w[i] - probe[i])) < 1e-9;
      any_variant = any_variant || same;
    }
    if (!kr().within_limits(s) && !any_variant) ++outside;
  }
  EXPECT_GT(outside, 0);
  for (const Joints& s : within) EXPECT_TRUE(kr().within_limits(s));
}

TEST(Inverse, WithinLimitsTolerance) {
  Joints q = robot_model("kuka_kr60_3").home();
  EXPECT_TRUE(kr().within_limits(q));
  q[4] = deg_to_rad(119.5);
  EXPECT_FALSE(kr().within_limits(q));
  EXPECT_TRUE(kr().within_limits(q, deg_to_rad(1.0)));
}

TEST(Inverse, UnreachablePoseHasNoSolution) {
  const Pose far = make_pose(Vec3(4.0, 0.0, 1.0));
  EXPECT_TRUE(kr().inverse(far).empty());
  EXPECT_TRUE(kr().inverse_unlimited(far).empty());
}

TEST(Closest, PicksTheSameBranchNoFlip) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int n = 0; n < 500; ++n) {
    const Joints q = testing::random_joints(rng, kr(), 0.05, deg_to_rad(5.0));
    if (testing::near_stretched_elbow(kr(), q, deg_to_rad(3.0))) continue;
    const auto sols = kr().inverse(kr().flange_pose(q));
    Joints previous = q;
    for (double& v : previous) v += noise(rng);
    const auto best = closest(sols, previous);
    ASSERT_TRUE(best.has_value());
    EXPECT_LT(max_abs_diff(*best, q), 1e-7);
  }
  EXPECT_FALSE(closest({}, robot_model("kuka_kr60_3").home()).has_value());
}

TEST(Closest, SolveAgreesWithClosestOfAllSolutions) {
  // Arm::solve picks per-axis turns without listing them; it must match closest(inverse(...)).
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  std::mt19937_64 rng(5);
  for (int n = 0; n < 500; ++n) {
    const Joints q = testing::random_joints(rng, kr(), 0.0, deg_to_rad(1.0));
    const Joints previous = testing::random_joints(rng, kr(), 0.0, 0.0);
    const Pose X = kr().flange_pose(q);
    const auto solved = arm.solve(X, previous);
    const auto expected = closest(kr().inverse(X), previous);
    ASSERT_TRUE(solved.has_value());
    ASSERT_TRUE(expected.has_value());
    EXPECT_NEAR(joint_distance(*solved, previous), joint_distance(*expected, previous), 1e-12);
    EXPECT_LT(max_abs_diff(*solved, *expected), 1e-12);
  }
}

TEST(Closest, WristAxesWeighLess) {
  const Joints a = {0, 0, 0, 0, 0, 0};
  Joints arm = a, wrist = a;
  arm[1] = 1.0;
  wrist[3] = 1.0;
  EXPECT_NEAR(joint_distance(a, arm), 1.0, 1e-15);
  EXPECT_LT(joint_distance(a, wrist), joint_distance(a, arm));
  EXPECT_DOUBLE_EQ(joint_distance(a, a), 0.0);
}

TEST(SingularWrist, OnlyTheSumOfA4AndA6Matters) {
  const Joints q = {0.2, -1.2, 1.5, 0.3, 0.0, 0.2};
  const Pose X_BF = kr().flange_pose(q);
  const auto sols = kr().inverse(X_BF);
  ASSERT_FALSE(sols.empty());
  expect_all_reach(sols, X_BF);
  bool found = false;
  for (const Joints& s : sols) {
    if (std::abs(s[4]) > 1e-9) continue;
    EXPECT_NEAR(wrap_angle(s[3] + s[5] - 0.5), 0.0, 1e-9);
    found = found || (std::abs(s[0] - q[0]) < 1e-9 && std::abs(s[1] - q[1]) < 1e-9);
  }
  EXPECT_TRUE(found);
}

TEST(SingularWrist, SolveKeepsA4WhereItWas) {
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  const Joints q = {0.2, -1.2, 1.5, 0.3, 0.0, 0.2};
  const Pose X = arm.tcp_pose(q);
  const Joints previous = {0.2, -1.2, 1.5, 1.0, 0.05, -0.4};
  const auto solved = arm.solve(X, previous);
  ASSERT_TRUE(solved.has_value()) << solved.error().message();
  EXPECT_NEAR((*solved)[3], 1.0, 1e-12);
  EXPECT_NEAR((*solved)[5], -0.5, 1e-9);
  EXPECT_LT(position_error(arm.tcp_pose(*solved), X), 1e-9);
  EXPECT_LT(rotation_error(arm.tcp_pose(*solved), X), 1e-9);
  // With A4 previously at 5 rad, the same pose is reached with A6 turned to match.
  const auto wound = arm.solve(X, {0.2, -1.2, 1.5, 5.0, 0.0, -4.5});
  ASSERT_TRUE(wound.has_value());
  EXPECT_NEAR((*wound)[3], 5.0, 1e-12);
  EXPECT_NEAR((*wound)[5], -4.5, 1e-9);
  EXPECT_LT(position_error(arm.tcp_pose(*wound), X), 1e-9);
}

TEST(Arm, BaseAndToolRoundTrip) {
  const Pose X_WB = make_pose(Vec3(0.5, -0.3, 0.2), Vec3(0.02, -0.05, kPi / 2));
  const Pose X_FT = make_pose(Vec3(0.01, 0.02, 0.25), Vec3(0.0, 0.3, 0.2));
  const Arm arm(kr(), X_WB, X_FT);
  EXPECT_EQ(&arm.model(), &kr());
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  for (int n = 0; n < 200; ++n) {
    const Joints q = testing::random_joints(rng, kr(), 0.05, deg_to_rad(5.0));
    if (testing::near_stretched_elbow(kr(), q, deg_to_rad(3.0))) continue;
    const Pose X_WT = arm.tcp_pose(q);
    EXPECT_LT(position_error(X_WT, X_WB * kr().flange_pose(q) * X_FT), 1e-12);
    Joints previous = q;
    for (double& v : previous) v += noise(rng);
    const auto solved = arm.solve(X_WT, previous);
    ASSERT_TRUE(solved.has_value()) << solved.error().message();
    EXPECT_LT(max_abs_diff(*solved, q), 1e-7);
    EXPECT_LT(position_error(arm.tcp_pose(*solved), X_WT), 1e-9);
    EXPECT_LT(rotation_error(arm.tcp_pose(*solved), X_WT), 1e-9);
    EXPECT_FALSE(arm.reach_problem(X_WT).has_value());
  }
}

TEST(ReachProblem, TooFar) {
  // Flange 3 m out at wrist height, pointing along +x: the wrist centre is at x = 2.83 m.
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  const Pose X = make_pose(Vec3(3.0, 0.0, 0.96), Vec3(0.0, kPi / 2, 0.0));
  const auto problem = arm.reach_problem(X);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, ReachProblem::Kind::kTooFar);
  // Shoulder (0.35, 0, 0.815) to wrist centre (2.83, 0, 0.96), less the 1.683 m arm.
  const double expected = std::hypot(2.83 - 0.35, 0.96 - 0.815) - (0.85 + std::hypot(0.145, 0.82));
  EXPECT_NEAR(problem->distance, expected, 1e-9);
  EXPECT_NEAR(problem->reach, 2.033, 0.001);
  EXPECT_EQ(to_string(problem->kind), "too_far");
  EXPECT_EQ(describe(*problem), "it is 0.80 m beyond the arm's 2.03 m reach");
}

TEST(ReachProblem, TooFarWithBaseAndTool) {
  // The same point seen through a moved base and a 0.2 m tool along the flange z.
  const Pose X_WB = make_pose(Vec3(1.0, 2.0, 0.0), Vec3(0.0, 0.0, kPi / 2));
  const Pose X_FT = make_pose(Vec3(0.0, 0.0, 0.2));
  const Arm arm(kr(), X_WB, X_FT);
  const Pose X_WT = X_WB * make_pose(Vec3(3.0, 0.0, 0.96), Vec3(0.0, kPi / 2, 0.0)) * X_FT;
  const auto problem = arm.reach_problem(X_WT);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, ReachProblem::Kind::kTooFar);
  EXPECT_NEAR(problem->distance, 0.80, 0.01);
}

TEST(ReachProblem, TooClose) {
  // Wrist centre on the A1 axis at shoulder height: 0.35 m from the shoulder either way, inside
  // the ≈0.46 m the elbow (A3 ≤ 158°) can fold to.
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  const Pose X = make_pose(Vec3(0.0, 0.0, 0.815 + 0.170));  // flange z up
  const auto problem = arm.reach_problem(X);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, ReachProblem::Kind::kTooClose);
  EXPECT_NEAR(problem->reach, 0.464, 0.001);
  EXPECT_NEAR(problem->distance, problem->reach - 0.35, 1e-9);
  EXPECT_EQ(to_string(problem->kind), "too_close");
  EXPECT_EQ(describe(*problem),
            "it is 0.11 m too close to the shoulder: the folded arm keeps its wrist at least "
            "0.46 m from the A2 axis");
}

TEST(ReachProblem, JointLimit) {
  // A5 = 125° is past ±119°; every other solution of this pose breaks a limit as well.
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  const Pose X = kr().flange_pose(deg(0, -90, 90, 0, 125, 0));
  const auto problem = arm.reach_problem(X);
  ASSERT_TRUE(problem.has_value());
  EXPECT_EQ(problem->kind, ReachProblem::Kind::kJointLimit);
  EXPECT_EQ(problem->axis, 5);
  EXPECT_NEAR(std::abs(problem->value), deg_to_rad(125), 1e-9);
  EXPECT_NEAR(std::abs(problem->limit), deg_to_rad(119), 1e-12);
  EXPECT_EQ(to_string(problem->kind), "joint_limit");
  const std::string text = describe(*problem);
  EXPECT_TRUE(text == "it would need A5 = 125°, beyond its limit of ±119°" ||
              text == "it would need A5 = -125°, beyond its limit of ±119°")
      << text;
}

TEST(ReachProblem, DescribeAsymmetricLimitAndCloseValues) {
  ReachProblem p{ReachProblem::Kind::kJointLimit};
  p.axis = 2;
  p.value = deg_to_rad(35.4);
  p.limit = deg_to_rad(35.0);
  p.range_min = deg_to_rad(-135.0);
  p.range_max = deg_to_rad(35.0);
  EXPECT_EQ(describe(p),
            "it would need A2 = 35.4°, beyond its limit of +35° (range -135° to +35°)");
}

TEST(Solve, ReportsWhyWithCodeAndWords) {
  const Arm arm(kr(), Pose::Identity(), Pose::Identity());
  const auto far = arm.solve(make_pose(Vec3(3.0, 0.0, 0.96), Vec3(0.0, kPi / 2, 0.0)), robot_model("kuka_kr60_3").home());
  ASSERT_FALSE(far.has_value());
  EXPECT_EQ(far.error().code(), ErrorCode::kInfeasible);
  EXPECT_EQ(far.error().message(),
            "the robot \"kuka_kr60_3\" cannot put its TCP at (3.000, 0.000, 0.960) m in the world: "
            "it is 0.80 m beyond the arm's 2.03 m reach; move the target closer to the robot, or "
            "the robot closer to it");
  const auto bent = arm.solve(kr().flange_pose(deg(0, -90, 90, 0, 125, 0)), robot_model("kuka_kr60_3").home());
  ASSERT_FALSE(bent.has_value());
  EXPECT_NE(bent.error().message().find("beyond its limit of ±119°"), std::string::npos)
      << bent.error().message();
}

}  // namespace
}  // namespace mortar::robot
