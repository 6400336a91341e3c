// Verifies the OPW forward kinematics against an independent orocos-KDL chain built from the URDF
// joint table of the shared spec KUKA_KR60_3.md (joint angle = controller angle), to 1e-9.
#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <random>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"
#include "test_util.hpp"

namespace mortar::robot {
namespace {

// The spec's URDF joints: origin xyz [m] and axis, then the fixed flange and tool0. A KDL joint
// rotates about an axis through its `origin` point without moving the frame there, so each
// URDF origin becomes the tip frame of the segment before it.
KDL::Chain urdf_chain() {
  struct Row {
    double x, y, z, ax, ay, az;
  };
  const Row rows[kAxes] = {
      {0.0, 0.0, 0.815, 0, 0, -1},   {0.350, 0.0, 0.0, 0, 1, 0}, {0.850, 0.0, 0.0, 0, 1, 0},
      {0.820, 0.0, 0.145, -1, 0, 0}, {0.0, 0.0, 0.0, 0, 1, 0},   {0.0, 0.0, 0.0, -1, 0, 0},
  };
  const KDL::Frame flange(KDL::Vector(0.170, 0.0, 0.0));
  const KDL::Frame tool0(KDL::Rotation::RPY(0.0, kPi / 2, 0.0));
  KDL::Chain chain;
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed),
                                KDL::Frame(KDL::Vector(rows[0].x, rows[0].y, rows[0].z))));
  for (int i = 0; i < kAxes; ++i) {
    const Row& r = rows[i];
    const KDL::Frame tip =
        i + 1 < kAxes ? KDL::Frame(KDL::Vector(rows[i + 1].x, rows[i + 1].y, rows[i + 1].z))
                      : flange * tool0;
    chain.addSegment(KDL::Segment("link_" + std::to_string(i + 1),
                                  KDL::Joint("A" + std::to_string(i + 1), KDL::Vector::Zero(),
                                             KDL::Vector(r.ax, r.ay, r.az), KDL::Joint::RotAxis),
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

TEST(KdlAgreement, ChainHasSixJoints) { EXPECT_EQ(urdf_chain().getNrOfJoints(), 6u); }

TEST(KdlAgreement, SanityPointsThroughKdl) {
  const KDL::Chain chain = urdf_chain();
  const Pose zero = kdl_fk(chain, {0, 0, 0, 0, 0, 0});
  EXPECT_LT((zero.translation() - Vec3(2.190, 0.0, 0.960)).norm(), 1e-12);
  EXPECT_LT((zero.linear().col(2) - Vec3::UnitX()).norm(), 1e-12);
  const Pose h = kdl_fk(chain, robot_model("kuka_kr60_3").home());
  EXPECT_LT((h.translation() - Vec3(1.170, 0.0, 1.640)).norm(), 1e-12);
  EXPECT_LT((h.linear().col(2) - Vec3(0, 0, -1)).norm(), 1e-12);
}

TEST(KdlAgreement, RandomConfigurations) {
  const RobotModel& kr = robot_model("kuka_kr60_3");
  const KDL::Chain chain = urdf_chain();
  const int samples = std::max(1000, testing::property_samples(1000));
  std::mt19937_64 rng(42);
  double worst_p = 0.0, worst_r = 0.0;
  for (int n = 0; n < samples; ++n) {
    const Joints q = testing::random_joints(rng, kr, 0.0, 0.0);
    const Pose ours = kr.flange_pose(q);
    const Pose theirs = kdl_fk(chain, q);
    worst_p = std::max(worst_p, position_error(ours, theirs));
    worst_r = std::max(worst_r, (ours.linear() - theirs.linear()).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
}

}  // namespace
}  // namespace mortar::robot
