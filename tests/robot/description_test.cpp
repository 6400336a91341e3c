// Verifies robot/description.hpp: every registered description is a consistent set of values
// (limits ordered and within a turn and a half, speeds and accelerations positive, the home
// inside the limits, unit joint axes, solids in the arm's frames with unique names, a known
// program language and a stated source), and the solver's name. The reference is the header's
// own conventions; the figures of each arm are checked against datasheets in kr60_3_test.cpp and
// robots_test.cpp.
#include "mortar/robot/description.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mortar/robot/registry.hpp"

namespace mortar::robot {
namespace {

TEST(Description, SolverNames) {
  EXPECT_EQ(to_string(Solver::kOpw), "opw");
  EXPECT_EQ(to_string(Solver::kUr), "ur");
}

class EveryDescription : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryDescription, LimitsSpeedsAndHomeAreConsistent) {
  const RobotDescription& d = robot_model(GetParam()).description();
  EXPECT_EQ(d.model, GetParam()) << "the registry's name is the description's";
  EXPECT_GT(d.payload, 0.0);
  EXPECT_GT(d.max_tcp_speed, 0.0);
  for (int i = 0; i < kAxes; ++i) {
    const AxisLimit& l = d.limits[static_cast<std::size_t>(i)];
    const std::string axis = GetParam() + " axis " + std::to_string(i + 1);
    EXPECT_LT(l.min, l.max) << axis;
    EXPECT_GE(l.min, -3 * kPi) << axis << ": a limit beyond one and a half turns";
    EXPECT_LE(l.max, 3 * kPi) << axis << ": a limit beyond one and a half turns";
    EXPECT_GT(l.max_speed, 0.0) << axis;
    EXPECT_GT(l.max_acceleration, 0.0) << axis << ": the trajectory needs an acceleration";
    const double h = d.home[static_cast<std::size_t>(i)];
    EXPECT_TRUE(h >= l.min && h <= l.max) << axis << ": home " << h << " rad outside [" << l.min << ", " << l.max << "]";
  }
}

TEST_P(EveryDescription, TheChainAndSolidsAreWellFormed) {
  const RobotDescription& d = robot_model(GetParam()).description();
  std::set<std::string> joint_names;
  for (const JointFrame& j : d.joints) {
    EXPECT_NEAR(j.axis.norm(), 1.0, 1e-12) << GetParam() << " joint " << j.name << " axis";
    EXPECT_FALSE(j.name.empty());
    joint_names.insert(j.name);
  }
  EXPECT_EQ(joint_names.size(), static_cast<std::size_t>(kAxes)) << "joint names are unique";
  EXPECT_LT((d.X_6F.linear() * d.X_6F.linear().transpose() - Mat3::Identity()).norm(), 1e-12) << "tool0 is a rotation";
  ASSERT_FALSE(d.solids.empty());
  std::set<std::string> solid_names;
  for (const Solid& s : d.solids) {
    EXPECT_TRUE(s.frame >= 0 && s.frame <= kAxes) << s.name << " in frame " << s.frame << ": the arm's frames are 0…6";
    EXPECT_FALSE(s.gripper) << s.name << ": the gripper is added by RobotGeometry, not described";
    EXPECT_FALSE(s.part.empty()) << s.name << " has no words for a sentence";
    EXPECT_GT(s.size.minCoeff(), 0.0) << s.name << " has an empty extent";
    solid_names.insert(s.name);
  }
  EXPECT_EQ(solid_names.size(), d.solids.size()) << "solid names are unique";
  EXPECT_TRUE(d.language == "krl" || d.language == "rapid" || d.language == "urscript") << d.language;
  EXPECT_FALSE(d.sources.empty()) << "where the numbers come from";
  EXPECT_GT(d.default_tool.translation().norm(), 0.0) << "a new scene gets a gripper";
}

TEST_P(EveryDescription, TheSolverHasItsParameters) {
  const RobotDescription& d = robot_model(GetParam()).description();
  if (d.solver == Solver::kOpw) {
    EXPECT_GT(d.opw.c2, 0.0);
    EXPECT_GT(d.opw.c3, 0.0);
    for (double s : d.opw.signs) EXPECT_TRUE(s == 1.0 || s == -1.0) << GetParam() << ": a sign " << s;
  } else {
    EXPECT_GT(d.ur.d1, 0.0);
    EXPECT_NE(d.ur.a2, 0.0);
    EXPECT_NE(d.ur.a3, 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Registered, EveryDescription, ::testing::ValuesIn(known_robots()));

}  // namespace
}  // namespace mortar::robot
