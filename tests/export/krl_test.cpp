// KUKA conventions: A/B/C = Rz(A)·Ry(B)·Rx(C) at its edge cases (B = ±90°, A/C wrap-around),
// Status/Turn bits across all eight arm configurations of the KR 60-3 (checked against the IK
// solver's solutions and the bit definitions of the KUKA manuals), and the $FLANGE frame against
// the known KUKA home pose (X 1170, Y 0, Z 1640, A 0, B 90, C 0 with no tool).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "mortar/export/krl.hpp"
#include "mortar/robot/registry.hpp"

namespace mortar::robot_program {
namespace {

double rot_diff_deg(const Mat3& a, const Mat3& b) {
  return rad_to_deg(Eigen::AngleAxisd(a.transpose() * b).angle());
}

TEST(AbcTest, PlainAnglesRoundTrip) {
  const auto abc = matrix_to_abc(abc_to_matrix(30.0, -20.0, 45.0));
  EXPECT_NEAR(abc[0], 30.0, 1e-9);
  EXPECT_NEAR(abc[1], -20.0, 1e-9);
  EXPECT_NEAR(abc[2], 45.0, 1e-9);
}

TEST(AbcTest, ConventionIsRzRyRx) {
  // A about z, B about y, C about x, applied in that order from the left.
  const Mat3 R = abc_to_matrix(90.0, 0.0, 0.0);
  EXPECT_TRUE(R.col(0).isApprox(Vec3::UnitY(), 1e-12));  // x turned onto y
  const Mat3 Rb = abc_to_matrix(0.0, 90.0, 0.0);
  EXPECT_TRUE(Rb.col(0).isApprox(-Vec3::UnitZ(), 1e-12));  // x turned down
  const Mat3 Rc = abc_to_matrix(0.0, 0.0, 90.0);
  EXPECT_TRUE(Rc.col(1).isApprox(Vec3::UnitZ(), 1e-12));  // y turned up
  const Mat3 Rall = abc_to_matrix(10.0, 20.0, 30.0);
  const Mat3 expect = (Eigen::AngleAxisd(deg_to_rad(10.0), Vec3::UnitZ()) *
                       Eigen::AngleAxisd(deg_to_rad(20.0), Vec3::UnitY()) *
                       Eigen::AngleAxisd(deg_to_rad(30.0), Vec3::UnitX())).toRotationMatrix();
  EXPECT_TRUE(Rall.isApprox(expect, 1e-12));
}

TEST(AbcTest, GimbalLockAtPlusAndMinus90) {
  for (double b : {90.0, -90.0}) {
    for (double a : {0.0, 30.0, -150.0, 180.0}) {
      for (double c : {0.0, 20.0, -75.0}) {
        const Mat3 R = abc_to_matrix(a, b, c);
        const auto abc = matrix_to_abc(R);
        EXPECT_DOUBLE_EQ(abc[1], b) << "A " << a << " C " << c;
        EXPECT_DOUBLE_EQ(abc[2], 0.0) << "C is 0 at B = ±90°";
        EXPECT_GT(abc[0], -180.0);
        EXPECT_LE(abc[0], 180.0);
        EXPECT_LT(rot_diff_deg(abc_to_matrix(abc[0], abc[1], abc[2]), R), 1e-9);
      }
    }
  }
}

TEST(AbcTest, NearGimbalLockStaysAccurate) {
  for (double b : {89.9999, 89.99999999, -89.9999, -89.99999999}) {
    const Mat3 R = abc_to_matrix(40.0, b, -25.0);
    const auto abc = matrix_to_abc(R);
    EXPECT_LT(rot_diff_deg(abc_to_matrix(abc[0], abc[1], abc[2]), R), 1e-6) << "B " << b;
  }
}

TEST(AbcTest, WrapAroundOfAAndC) {
  // ±180° are one angle: written as +180°.
  auto abc = matrix_to_abc(abc_to_matrix(-180.0, 10.0, -180.0));
  EXPECT_NEAR(abc[0], 180.0, 1e-9);
  EXPECT_NEAR(abc[2], 180.0, 1e-9);
  abc = matrix_to_abc(abc_to_matrix(190.0, 0.0, -190.0));
  EXPECT_NEAR(abc[0], -170.0, 1e-9);
  EXPECT_NEAR(abc[2], 170.0, 1e-9);
  // Just either side of the cut.
  abc = matrix_to_abc(abc_to_matrix(179.9999, 0.0, -179.9999));
  EXPECT_NEAR(abc[0], 179.9999, 1e-7);
  EXPECT_NEAR(abc[2], -179.9999, 1e-7);
  // The gripper pointing straight down (the plan's grasp): C = 180, not −180.
  const Mat3 down = Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();
  abc = matrix_to_abc(down);
  EXPECT_NEAR(abc[0], 0.0, 1e-9);
  EXPECT_NEAR(abc[1], 0.0, 1e-9);
  EXPECT_NEAR(abc[2], 180.0, 1e-9);
}

TEST(AbcTest, SeededRandomRotationsRoundTrip) {
  std::mt19937_64 rng(20240605);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Mat3 R = q.toRotationMatrix();
    const auto abc = matrix_to_abc(R);
    ASSERT_GT(abc[0], -180.0);
    ASSERT_LE(abc[0], 180.0);
    ASSERT_GE(abc[1], -90.0);
    ASSERT_LE(abc[1], 90.0);
    ASSERT_GT(abc[2], -180.0);
    ASSERT_LE(abc[2], 180.0);
    ASSERT_LT(rot_diff_deg(abc_to_matrix(abc[0], abc[1], abc[2]), R), 1e-6) << i;
  }
}

TEST(KrlFrameTest, KukaFlangeAtHomeMatchesTheKnownPose) {
  const auto& model = robot::robot_model("kuka_kr60_3");
  const Pose X_B_flange = model.flange_pose(robot::robot_model("kuka_kr60_3").home()) * X_flange_tool0().inverse();
  const KrlFrame f = pose_to_krl(X_B_flange);
  EXPECT_NEAR(f.x, 1170.0, 1e-6);
  EXPECT_NEAR(f.y, 0.0, 1e-6);
  EXPECT_NEAR(f.z, 1640.0, 1e-6);
  EXPECT_NEAR(f.a, 0.0, 1e-6);
  EXPECT_NEAR(f.b, 90.0, 1e-6);
  EXPECT_NEAR(f.c, 0.0, 1e-6);
}

TEST(StatusTurnTest, HomeIsS2T2) {
  // The familiar S 'B010': basic area, elbow up, A5 > 0; T 'B000010': only A2 is negative.
  const auto& model = robot::robot_model("kuka_kr60_3");
  EXPECT_EQ(status_bits(model, robot::robot_model("kuka_kr60_3").home()), 2);
  EXPECT_EQ(turn_bits(robot::robot_model("kuka_kr60_3").home()), 2);
  EXPECT_EQ(bit_string(2, 3), "'B010'");
}

TEST(StatusTurnTest, BitsFollowTheirAxes) {
  const auto& model = robot::robot_model("kuka_kr60_3");
  robot::Joints q = robot::robot_model("kuka_kr60_3").home();
  q[4] = deg_to_rad(-30.0);
  EXPECT_EQ(status_bits(model, q) & 4, 4) << "A5 < 0 sets bit 2";
  q = robot::robot_model("kuka_kr60_3").home();
  q[2] = deg_to_rad(5.0);  // below the stretched arm at 10.03°: elbow down
  EXPECT_EQ(status_bits(model, q) & 2, 0);
  q[2] = deg_to_rad(15.0);
  EXPECT_EQ(status_bits(model, q) & 2, 2);
  q = robot::robot_model("kuka_kr60_3").home();
  q[1] = deg_to_rad(-120.0);  // upper arm leaning back, forearm pointing back: wrist behind A1
  q[2] = deg_to_rad(-30.0);
  EXPECT_EQ(status_bits(model, q) & 1, 1);
  robot::Joints t{deg_to_rad(-1), deg_to_rad(1), deg_to_rad(-1), deg_to_rad(1), deg_to_rad(-1), deg_to_rad(1)};
  EXPECT_EQ(turn_bits(t), 0b010101);
  // Round-off around 0 is 0: the bit stays clear.
  robot::Joints z{-1e-12, 0, 0, -1e-12, 1, 0};
  EXPECT_EQ(turn_bits(z), 0);
}

// Poses whose IK has all eight base solutions (not near a singularity).
std::vector<Pose> general_poses(const robot::RobotModel& model, int count) {
  std::mt19937_64 rng(7);
  std::vector<Pose> out;
  for (int tries = 0; tries < 20000 && static_cast<int>(out.size()) < count; ++tries) {
    robot::Joints q{};
    for (int i = 0; i < robot::kAxes; ++i) {
      const auto& lim = model.limits()[static_cast<std::size_t>(i)];
      std::uniform_real_distribution<double> u(std::max(lim.min, -kPi) + 0.2, std::min(lim.max, kPi) - 0.2);
      q[static_cast<std::size_t>(i)] = u(rng);
    }
    if (std::abs(q[4]) < 0.2) continue;
    const Pose X = model.flange_pose(q);
    if (model.inverse_unlimited(X).size() >= 8) out.push_back(X);
  }
  return out;
}

TEST(StatusTurnTest, EightConfigurationsHaveEightStatuses) {
  const auto& model = robot::robot_model("kuka_kr60_3");
  const auto poses = general_poses(model, 200);
  ASSERT_EQ(poses.size(), 200u);
  for (const Pose& X : poses) {
    std::set<int> statuses;
    for (const auto& q : model.inverse_unlimited(X)) {
      // Only the base solutions (every angle in (−180°, 180°]) stand for a configuration.
      bool base = true;
      for (double v : q) base = base && v > -kPi && v <= kPi;
      if (base) statuses.insert(status_bits(model, q));
    }
    EXPECT_EQ(statuses.size(), 8u) << "all eight configurations, each its own Status";
  }
}

TEST(StatusTurnTest, EverySolutionMapsToItsOwnStatusTurnAndBack) {
  const auto& model = robot::robot_model("kuka_kr60_3");
  std::size_t most = 0;
  std::set<int> statuses_seen;
  for (const Pose& X : general_poses(model, 200)) {
    const auto solutions = model.inverse(X);
    std::set<std::pair<int, int>> keys;
    for (const auto& q : solutions) {
      const int s = status_bits(model, q), t = turn_bits(q);
      statuses_seen.insert(s);
      EXPECT_TRUE(keys.insert({s, t}).second) << "two solutions share S " << s << " T " << t;
      const auto back = joints_for(model, X, s, t);
      ASSERT_TRUE(back.has_value());
      for (int i = 0; i < robot::kAxes; ++i) EXPECT_NEAR((*back)[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)], 1e-9);
    }
    most = std::max(most, solutions.size());
  }
  EXPECT_GE(most, 8u);
  EXPECT_EQ(statuses_seen.size(), 8u) << "every Status value occurs within the joint limits";
}

}  // namespace
}  // namespace mortar::robot_program
