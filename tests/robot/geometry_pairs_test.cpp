// Verifies robot/geometry_pairs.hpp on solids placed by hand around the KR 60-3's joint chain,
// where the answer is known without the derivation: two boxes about the A2 axis always touch,
// two boxes of the same link that are apart never meet, two that overlap always touch, two
// boxes far from every shared axis are checked; the flange frame belongs to body 6; every pair
// is listed once, in index order; a larger pad joins what a smaller one leaves apart. The FCL
// check of the real arms' pairs over sampled configurations is tests/execute/self_collision_test.cpp.
#include "mortar/robot/geometry_pairs.hpp"

#include <gtest/gtest.h>

#include <string>

#include "mortar/robot/registry.hpp"

namespace mortar::robot {
namespace {

Solid box(const std::string& name, int frame, const Pose& X_LS, double edge) {
  Solid s;
  s.name = name;
  s.part = "the " + name;
  s.frame = frame;
  s.X_LS = X_LS;
  s.size = Vec3::Constant(edge);
  return s;
}

// The KR 60-3's chain with the given solids and no gripper (a tool of zero length).
RobotGeometry with_solids(std::vector<Solid> solids) {
  RobotDescription d = robot_model("kuka_kr60_3").description();
  d.solids = std::move(solids);
  return RobotGeometry(d, Pose::Identity());
}

PairRelation relation(const std::vector<SolidPair>& pairs, std::size_t a, std::size_t b) {
  for (const SolidPair& p : pairs) {
    if (p.a == a && p.b == b) return p.relation;
  }
  ADD_FAILURE() << "no pair (" << a << ", " << b << ")";
  return PairRelation::kChecked;
}

TEST(GeometryPairs, FlangeIsOnTheLastLinksBody) {
  EXPECT_EQ(body_of(kFlangeFrame), kAxes);
  for (int f = 0; f <= kAxes; ++f) EXPECT_EQ(body_of(f), f);
}

TEST(GeometryPairs, RelationNames) {
  EXPECT_EQ(to_string(PairRelation::kChecked), "checked");
  EXPECT_EQ(to_string(PairRelation::kAlwaysTouching), "always touching");
  EXPECT_EQ(to_string(PairRelation::kRigidApart), "rigid, apart");
}

TEST(GeometryPairs, HandPlacedSolidsGetTheRelationTheirPlaceGives) {
  const RobotGeometry chain = with_solids({});
  const auto X = chain.frames(Joints{});
  // Frame 2's origin lies on the A2 axis; expressed in frame 1 it is where link 1 holds A2.
  const Pose X_1_2 = X[1].inverse() * X[2];
  const Pose a2_in_1 = X_1_2;
  const Pose up_link2 = make_pose(Vec3(0.5, 0, 0));  // 0.5 m along link 2's x, off the A2 axis
  const auto g = with_solids({
      box("shoulder", 1, a2_in_1, 0.10),          // 0: about the A2 axis in link 1
      box("arm_root", 2, Pose::Identity(), 0.10), // 1: about the A2 axis in link 2 → always touching 0
      box("arm_far", 2, up_link2, 0.10),          // 2: on link 2, 0.5 m from arm_root: rigid, apart
      box("arm_mid", 2, make_pose(Vec3(0.04, 0, 0)), 0.10),  // 3: overlaps arm_root on one body
      box("base_far", 0, make_pose(Vec3(-0.6, 0, 0.1)), 0.10), // 4: far behind A1
  });
  ASSERT_EQ(g.solids().size(), 5u) << "a tool of zero length adds no gripper";
  const auto pairs = solid_pairs(g, 0.0);
  EXPECT_EQ(relation(pairs, 0, 1), PairRelation::kAlwaysTouching) << "shoulder / arm_root share a point of A2";
  EXPECT_EQ(relation(pairs, 1, 2), PairRelation::kRigidApart) << "arm_root / arm_far: one link, 0.4 m apart";
  EXPECT_EQ(relation(pairs, 1, 3), PairRelation::kAlwaysTouching) << "arm_root / arm_mid overlap on one link";
  EXPECT_EQ(relation(pairs, 0, 2), PairRelation::kChecked) << "arm_far swings away from the shoulder";
  EXPECT_EQ(relation(pairs, 2, 4), PairRelation::kChecked) << "base_far / arm_far move relative to each other";
}

TEST(GeometryPairs, EveryPairOnceInIndexOrder) {
  const auto& m = robot_model("kuka_kr60_3");
  const RobotGeometry g(m.description(), m.description().default_tool);
  const auto pairs = solid_pairs(g, 0.01);
  const std::size_t n = g.solids().size();
  ASSERT_EQ(pairs.size(), n * (n - 1) / 2);
  std::size_t k = 0;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b, ++k) {
      EXPECT_EQ(pairs[k].a, a);
      EXPECT_EQ(pairs[k].b, b);
    }
  }
  // The gripper's body and its jaws are bolted together and touch.
  std::size_t body = n, jaw = n;
  for (std::size_t i = 0; i < n; ++i) {
    if (g.solids()[i].name == "gripper_body") body = i;
    if (g.solids()[i].name == "jaw_left") jaw = i;
  }
  ASSERT_LT(body, jaw);
  ASSERT_LT(jaw, n);
  EXPECT_EQ(relation(pairs, body, jaw), PairRelation::kAlwaysTouching);
}

TEST(GeometryPairs, APadJoinsWhatIsJustApart) {
  // Two boxes of one link with a 10 mm gap: apart with no pad, touching with 6 mm on each.
  const auto g = with_solids({box("a", 3, Pose::Identity(), 0.10), box("b", 3, make_pose(Vec3(0.11, 0, 0)), 0.10)});
  EXPECT_EQ(solid_pairs(g, 0.0)[0].relation, PairRelation::kRigidApart);
  EXPECT_EQ(solid_pairs(g, 0.006)[0].relation, PairRelation::kAlwaysTouching);
}

}  // namespace
}  // namespace mortar::robot
