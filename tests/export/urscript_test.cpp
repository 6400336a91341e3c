// Verifies export/urscript.hpp on its own: rotation vectors against rotations whose axis and
// angle are known (a quarter turn about z is (0, 0, π/2)), their round trip, the half-turn sign
// kept toward the previous vector; and the URScript reader against a script written here by hand,
// with its refusals naming the line.
#include "mortar/export/urscript.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "../support/property.hpp"

namespace mortar::robot_program {
namespace {

Mat3 about(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

TEST(RotationVector, KnownRotations) {
  EXPECT_LT(rotation_vector(Mat3::Identity()).norm(), 1e-15);
  EXPECT_LT((rotation_vector(about(Vec3::UnitZ(), kPi / 2)) - Vec3(0, 0, kPi / 2)).norm(), 1e-12);
  EXPECT_LT((rotation_vector(about(Vec3::UnitX(), -kPi / 3)) - Vec3(-kPi / 3, 0, 0)).norm(), 1e-12);
  // An angle beyond π comes back as the shorter turn the other way.
  EXPECT_LT((rotation_vector(about(Vec3::UnitY(), 1.5 * kPi)) - Vec3(0, -kPi / 2, 0)).norm(), 1e-12);
  EXPECT_LT((from_rotation_vector(Vec3(0, 0, kPi / 2)) * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-12);
  EXPECT_TRUE(from_rotation_vector(Vec3::Zero()).isIdentity(0.0));
}

TEST(RotationVector, AHalfTurnKeepsTheSideOfThePreviousVector) {
  const Mat3 down = about(Vec3(1, 1, 0), kPi);  // a tool pointing down, half a turn about a level axis
  const Vec3 a = rotation_vector(down, Vec3(1, 1, 0));
  const Vec3 b = rotation_vector(down, Vec3(-1, -1, 0));
  EXPECT_NEAR(a.norm(), kPi, 1e-9);
  EXPECT_LT((a + b).norm(), 1e-9) << "the two hints give opposite vectors";
  EXPECT_GT(a.dot(Vec3(1, 1, 0)), 0.0);
  EXPECT_LT((from_rotation_vector(a) - down).norm(), 1e-9);
  EXPECT_LT((from_rotation_vector(b) - down).norm(), 1e-9);
}

TEST(RotationVector, RoundTripsOfRandomRotations) {
  const int n = mortar::testing::property_samples(2000);
  const std::uint64_t seed = mortar::testing::property_seed(20261224);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized();
    const Mat3 R = q.toRotationMatrix();
    const Vec3 r = rotation_vector(R);
    ASSERT_LE(r.norm(), kPi + 1e-12) << mortar::testing::trace(seed, k, n);
    ASSERT_LT((from_rotation_vector(r) - R).norm(), 1e-9) << mortar::testing::trace(seed, k, n);
  }
}

const char* kScript =
    "def wall_test():\n"
    "  # plan checksum fnv1a64:0123456789abcdef\n"
    "  set_tcp(p[0, 0, 0.2, 0, 0, 0])\n"
    "  set_payload(2.5)\n"
    "  movej([0, -1.5708, 1.5708, -1.5708, -1.5708, 0], a=1.0, v=0.5)\n"
    "  movel(p[0.1, -0.2, 0.3, 0, 3.14159265358979, 0], a=0.5, v=0.25)  # above the brick\n"
    "  set_digital_out(1, True)\n"
    "  set_digital_out(1, False)\n"
    "end\n";

TEST(UrscriptReader, ReadsAHandWrittenScript) {
  auto p = read_urscript(kScript);
  ASSERT_TRUE(p) << p.error().message();
  EXPECT_EQ(p->name, "wall_test");
  EXPECT_EQ(p->checksum, "fnv1a64:0123456789abcdef");
  ASSERT_TRUE(p->tcp && p->payload);
  EXPECT_LT((p->tcp->translation() - Vec3(0, 0, 0.2)).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(*p->payload, 2.5);
  ASSERT_EQ(p->moves.size(), 2u);
  EXPECT_EQ(p->moves[0].kind, "movej");
  EXPECT_TRUE(p->moves[0].joint_target);
  EXPECT_DOUBLE_EQ(p->moves[0].joints[1], -1.5708);
  EXPECT_EQ(p->moves[1].kind, "movel");
  EXPECT_LT((p->moves[1].pose.translation() - Vec3(0.1, -0.2, 0.3)).norm(), 1e-12);
  EXPECT_LT((p->moves[1].pose.linear() * Vec3::UnitZ() - Vec3(0, 0, -1)).norm(), 1e-9);  // half a turn about y
  EXPECT_EQ(p->gripper, (std::vector<bool>{true, false}));
}

TEST(UrscriptReader, RefusalsNameTheLine) {
  auto no_def = read_urscript("movej([0, 0, 0, 0, 0, 0])\n");
  ASSERT_FALSE(no_def);
  EXPECT_EQ(no_def.error().code(), ErrorCode::kBadInput);
  EXPECT_NE(no_def.error().message().find("no def"), std::string::npos) << no_def.error().message();
  auto short_move = read_urscript("def m():\n  movej([0, 0, 0])\nend\n");
  ASSERT_FALSE(short_move);
  EXPECT_EQ(short_move.error().message(), "URScript line 2: movej needs 6 joint values");
  auto short_pose = read_urscript("def m():\n  set_tcp(p[0, 0, 0.2])\nend\n");
  ASSERT_FALSE(short_pose);
  EXPECT_EQ(short_pose.error().message(), "URScript line 2: set_tcp needs 6 numbers");
}

}  // namespace
}  // namespace mortar::robot_program
