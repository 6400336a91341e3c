// Verifies every registered robot's forward kinematics (its closed-form solver's: OPW or the UR
// family's DH) against an independent orocos-KDL chain built from the URDF joint chain of its
// description (joint angle = controller angle), to 1e-9 over the 10,000 seeded configurations of
// the IK round trips (ik_property_test.cpp), and
// at published sanity points: the KR 60-3's of the shared spec KUKA_KR60_3.md, the IRB 4600's
// (a1 + c3 + c4, c1 + c2 − a2 at all axes 0) and the UR10e's (−(a2 + a3), d4 + d6, d1 − d5 at all
// joints 0, in base_link).
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <cstdint>
#include <random>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

KDL::Frame to_kdl(const Vec3& xyz, const Vec3& rpy) {
  return KDL::Frame(KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z()), KDL::Vector(xyz.x(), xyz.y(), xyz.z()));
}

// The description's URDF joints as a KDL chain. A KDL joint rotates about an axis through the
// segment's root without moving it there, so each URDF joint origin (xyz, rpy) becomes the tip
// frame of the segment before it, and the fixed flange tool0 the last tip.
KDL::Chain urdf_chain(const RobotDescription& d) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed), to_kdl(d.joints[0].origin, d.joints[0].origin_rpy)));
  for (int i = 0; i < kAxes; ++i) {
    const JointFrame& j = d.joints[static_cast<std::size_t>(i)];
    KDL::Frame tip;
    if (i + 1 < kAxes) {
      const JointFrame& next = d.joints[static_cast<std::size_t>(i) + 1];
      tip = to_kdl(next.origin, next.origin_rpy);
    } else {
      const Vec3 rpy = matrix_to_rpy(d.X_6F.linear());
      tip = to_kdl(d.X_6F.translation(), rpy);
    }
    chain.addSegment(KDL::Segment(
        "link_" + std::to_string(i + 1),
        KDL::Joint(j.name, KDL::Vector::Zero(), KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z()), KDL::Joint::RotAxis),
        tip));
  }
  return chain;
}

Pose kdl_fk(const KDL::Chain& chain, const Joints& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::JntArray j(kAxes);
  for (int i = 0; i < kAxes; ++i) j(i) = q[i];
  KDL::Frame F;
  EXPECT_GE(fk.JntToCart(j, F), 0);
  Pose X = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    X.translation()[r] = F.p(r);
    for (int c = 0; c < 3; ++c) X.linear()(r, c) = F.M(r, c);
  }
  return X;
}

// KDL's own error measure counts a rotation under 1e-6 rad as none (Rotation::GetRotAngle), so
// its LMA stops with up to that much left, which a wrist near its singularity turns into 1e-5 rad
// of A4/A6. A few Gauss–Newton steps with KDL's Jacobian and KDL's forward kinematics (the error
// measured in full precision) finish the convergence.
void polish(const KDL::Chain& chain, const Pose& X_goal, KDL::JntArray& q) {
  KDL::ChainJntToJacSolver jac_solver(chain);
  KDL::Jacobian J(kAxes);
  for (int it = 0; it < 5; ++it) {
    Joints qa{};
    for (int i = 0; i < kAxes; ++i) qa[static_cast<std::size_t>(i)] = q(i);
    const Pose X = kdl_fk(chain, qa);
    Eigen::Matrix<double, 6, 1> e;
    e.head<3>() = X_goal.translation() - X.translation();
    const Eigen::AngleAxisd aa(X_goal.linear() * X.linear().transpose());
    e.tail<3>() = aa.angle() * aa.axis();
    if (e.norm() < 1e-15) return;
    jac_solver.JntToJac(q, J);
    const Eigen::Matrix<double, 6, 1> dq = J.data.jacobiSvd(Eigen::ComputeFullU | Eigen::ComputeFullV).solve(e);
    for (int i = 0; i < kAxes; ++i) q(i) += dq(i);
  }
}

class KdlAgreement : public ::testing::TestWithParam<std::string> {};

TEST_P(KdlAgreement, ChainHasSixJoints) {
  EXPECT_EQ(urdf_chain(robot_model(GetParam()).description()).getNrOfJoints(), 6u);
}

TEST_P(KdlAgreement, RandomConfigurations) {
  const RobotModel& m = robot_model(GetParam());
  const KDL::Chain chain = urdf_chain(m.description());
  const int samples = testing::property_samples(10000);
  std::mt19937_64 rng(testing::property_seed(20240601));  // the samples of ik_property_test's round trips
  double worst_p = 0.0, worst_r = 0.0;
  for (int n = 0; n < samples; ++n) {
    const Joints q = testing::random_joints(rng, m, 0.0, deg_to_rad(1.0));
    const Pose ours = m.flange_pose(q);
    const Pose theirs = kdl_fk(chain, q);
    worst_p = std::max(worst_p, position_error(ours, theirs));
    worst_r = std::max(worst_r, (ours.linear() - theirs.linear()).cwiseAbs().maxCoeff());
  }
  std::printf("%s: %d configurations, worst %.2e m, %.2e (rotation matrix entries)\n", m.name().c_str(), samples,
              worst_p, worst_r);
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

// KDL's numerical IK from a seed near a random configuration (within 0.3 rad per joint, so it
// sometimes converges to another branch) must land on one of mortar's closed-form solutions.
// Samples near a singular wrist or elbow are skipped: there the solutions form a continuum.
TEST_P(KdlAgreement, NumericalIkSolutionsAreAmongOurs) {
  const RobotModel& m = robot_model(GetParam());
  const KDL::Chain chain = urdf_chain(m.description());
  KDL::ChainIkSolverPos_LMA lma(chain, 1e-14, 2000);
  const int samples = testing::property_samples(500);
  const std::uint64_t seed = testing::property_seed(20261224);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.3);
  int compared = 0, unconverged = 0, outside = 0, missing = 0, other_branch = 0;
  for (int n = 0; n < samples; ++n) {
    const Joints q = testing::random_joints(rng, m, 0.05, deg_to_rad(5.0));
    KDL::JntArray start(kAxes), got(kAxes);
    for (int i = 0; i < kAxes; ++i) start(i) = q[static_cast<std::size_t>(i)] + noise(rng);
    const Pose X_BF = m.flange_pose(q);
    const bool stretched = m.solver() == Solver::kUr ? std::abs(std::sin(q[2])) < 0.05
                                                     : testing::near_stretched_elbow(m, q, 0.05);
    if (stretched) continue;
    KDL::Frame goal;
    for (int r = 0; r < 3; ++r) {
      goal.p(r) = X_BF.translation()[r];
      for (int c = 0; c < 3; ++c) goal.M(r, c) = X_BF.linear()(r, c);
    }
    lma.CartToJnt(start, goal, got);
    polish(chain, X_BF, got);
    Joints q_kdl{};
    for (int i = 0; i < kAxes; ++i) q_kdl[static_cast<std::size_t>(i)] = got(i);
    const Pose X_kdl = m.flange_pose(q_kdl);
    if (position_error(X_kdl, X_BF) > 1e-10 || rotation_error(X_kdl, X_BF) > 1e-10) {
      ++unconverged;
      continue;
    }
    if (!m.within_limits(q_kdl) || std::abs(std::sin(q_kdl[4])) < deg_to_rad(1.0)) {
      ++outside;  // a solution mortar rightly does not list, or a singular wrist
      continue;
    }
    ++compared;
    other_branch += testing::max_abs_diff(q_kdl, q) > 1e-6;
    const auto ours = m.inverse(X_BF);
    if (!testing::contains(ours, q_kdl, 1e-6) && ++missing <= 5) {
      ADD_FAILURE() << testing::trace(seed, n, samples) << ": KDL's solution " << ::testing::PrintToString(q_kdl)
                    << " (from " << ::testing::PrintToString(q) << ") is not among mortar's " << ours.size()
                    << " solutions";
    }
  }
  std::printf("%s: %d of %d samples compared (%d on another branch than the sample), %d not converged, "
              "%d outside the limits or singular\n",
              m.name().c_str(), compared, samples, other_branch, unconverged, outside);
  EXPECT_EQ(missing, 0);
  EXPECT_GE(compared, samples / 2) << "too few samples converged inside the limits to say anything";
}

INSTANTIATE_TEST_SUITE_P(EveryRobot, KdlAgreement, ::testing::ValuesIn(known_robots()),
                         [](const auto& info) { return info.param; });

struct SanityPoint {
  const char* model;
  Joints q_deg;
  Vec3 p;       // [m] tool0 in the robot base frame
  Vec3 z;       // tool0's z axis
};

TEST(KdlAgreement, SanityPointsThroughKdl) {
  const SanityPoint points[] = {
      {"kuka_kr60_3", {0, 0, 0, 0, 0, 0}, Vec3(2.190, 0.0, 0.960), Vec3::UnitX()},
      {"kuka_kr60_3", {0, -90, 90, 0, 90, 0}, Vec3(1.170, 0.0, 1.640), -Vec3::UnitZ()},
      {"abb_irb4600_60_205", {0, 0, 0, 0, 0, 0}, Vec3(1.270, 0.0, 1.570), Vec3::UnitX()},
      {"abb_irb4600_60_205", {0, 0, 0, 0, 90, 0}, Vec3(1.135, 0.0, 1.435), -Vec3::UnitZ()},
      {"ur10e", {0, 0, 0, 0, 0, 0}, Vec3(1.18425, 0.2907, 0.06085), Vec3::UnitY()},
      {"ur10e", {0, -90, 0, -90, 0, 0}, Vec3(0.0, 0.2907, 1.4848), Vec3::UnitY()},
  };
  for (const SanityPoint& s : points) {
    SCOPED_TRACE(s.model);
    const RobotModel& m = robot_model(s.model);
    Joints q{};
    for (int i = 0; i < kAxes; ++i) q[static_cast<std::size_t>(i)] = deg_to_rad(s.q_deg[static_cast<std::size_t>(i)]);
    for (const Pose& X : {kdl_fk(urdf_chain(m.description()), q), m.flange_pose(q)}) {
      EXPECT_LT((X.translation() - s.p).norm(), 1e-9);
      EXPECT_LT((X.linear().col(2) - s.z).norm(), 1e-9);
    }
  }
}

}  // namespace
}  // namespace mortar::robot
