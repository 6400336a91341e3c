// Verifies the gripper's jaws at the opening they have (docs/ROBOTS.md, "The gripper"): the
// collision checks test them where the opening puts them (a neighbour just inside the jaw's
// outer face is hit, one just outside it is clear, and what a check learnt at one opening never
// answers for another); the opening follows the object; and the planner turns its grip a
// quarter turn where that spares a taller neighbour, checked by an independent replay of the
// jaws' boxes (jaw_replay.hpp).
#include <gtest/gtest.h>

#include "jaw_replay.hpp"
#include "mortar/execute/collision.hpp"
#include "mortar/robot/registry.hpp"

namespace mortar::execute {
namespace {

scene::Object block(const std::string& name, const std::string& type, const Pose& X_WO, const Vec3& size,
                    const std::string& on = "") {
  scene::Object o;
  o.name = name;
  o.type = type;
  o.size = size;
  o.X_WO = X_WO;
  o.on = on;
  return o;
}

scene::Scene cell(std::vector<scene::Object> objects) {
  scene::RobotSetup r;
  r.X_FT = make_pose(Vec3(0, 0, 0.2));
  return scene::Scene("jaws", r, std::move(objects));
}

TEST(GripperDescription, TheOpeningFollowsTheObjectUpToTheStroke) {
  const robot::GripperDescription g;
  EXPECT_DOUBLE_EQ(g.opening(0.05, false), 0.025 + g.clearance);
  EXPECT_DOUBLE_EQ(g.opening(0.05, true), 0.025);
  // Wider than the stroke: fully open, as the jaws stood before they followed the object.
  EXPECT_DOUBLE_EQ(g.opening(0.1025, false), g.max_opening);
  EXPECT_DOUBLE_EQ(g.opening(0.215, true), g.max_opening);
  EXPECT_DOUBLE_EQ(g.jaw_centre(g.max_opening), 0.065) << "the paper's gripper: jaws centred 6.5 cm out";
}

// A 5 cm cube under the TCP at home and a post beside it along the flange's x, its near face
// `face` from the TCP axis.
struct Planted {
  scene::Scene scene;
  robot::RobotGeometry geometry;
};
Planted planted(double face) {
  const auto base = cell({});
  const auto g = make_geometry(base);
  const Pose X_WF = g.frames(robot::robot_model("kuka_kr60_3").home())[robot::kFlangeFrame];
  const Pose X_WT = X_WF * base.robot().X_FT;
  const Vec3 cube(0.05, 0.05, 0.05);
  auto s = cell({block("cube", "block", X_WT * make_pose(Vec3(0, 0, 0.025)), cube),
                 block("post", "post", X_WF * make_pose(Vec3(face + 0.025, 0, 0.15)), Vec3(0.05, 0.05, 0.08))});
  return {s, make_geometry(s)};
}

TEST(JawOpening, ANeighbourInsideTheOpenJawIsHitAndOneJustOutsideIsNot) {
  const robot::Joints home = robot::robot_model("kuka_kr60_3").home();
  const robot::GripperDescription gd;
  const double open = gd.opening(0.05, false);
  const double outer = open + gd.jaw_thickness;  // the jaw's outer face from the axis
  Allowed on_cube;
  on_cube.gripper = {0};
  {
    const Planted in = planted(outer - 0.002);
    CollisionWorld w(in.scene, in.geometry);
    w.set_jaw_opening(open);
    auto c = w.check(home, on_cube);
    ASSERT_TRUE(c) << "a post 2 mm inside the open jaw's outer face must be hit";
    EXPECT_EQ(c->part, "the gripper's jaw");
    EXPECT_EQ(c->obstacle, "post");
  }
  const Planted out = planted(outer + 0.002);
  CollisionWorld w(out.scene, out.geometry);
  EXPECT_TRUE(w.check(home, on_cube)) << "fully open (as the jaws start), the jaw reaches the post";
  w.set_jaw_opening(open);
  EXPECT_DOUBLE_EQ(w.jaw_opening(), open);
  EXPECT_FALSE(w.check(home, on_cube)) << "open for the cube, the jaw keeps 2 mm from the post";
  // What the clear check learnt must not answer once the jaws open wider again, nor the reverse.
  w.set_jaw_opening(gd.max_opening);
  EXPECT_TRUE(w.check(home, on_cube));
  EXPECT_TRUE(w.check(home, on_cube, /*padded=*/true));
  w.set_jaw_opening(open);
  EXPECT_FALSE(w.check(home, on_cube));
  w.set_jaw_opening(1.0);  // beyond the stroke: fully open, no wider
  EXPECT_DOUBLE_EQ(w.jaw_opening(), gd.max_opening);
}

TEST(JawOpening, TheJawBoxesAreTheSolidsTheChecksTest) {
  const Planted p = planted(0.3);
  const Pose X_WF = p.geometry.frames(robot::robot_model("kuka_kr60_3").home())[robot::kFlangeFrame];
  const auto jaws = p.geometry.jaw_boxes(X_WF, 0.035);
  ASSERT_EQ(jaws.size(), 2u);
  for (const Box& b : jaws) {
    const Vec3 p_F = X_WF.inverse(Eigen::Isometry) * b.centre();
    EXPECT_NEAR(std::abs(p_F.x()), 0.035 + 0.0125, 1e-12);
    EXPECT_NEAR(b.size.x(), 0.025, 1e-12);
    EXPECT_NEAR(b.size.y(), 0.10, 1e-12);
  }
}

// A supply table with a 5 cm cube at its centre and taller posts beside it at the given gaps
// (face to face; none where 0) along x and along y; a work table to put the cube on.
scene::Scene pick_beside_posts(double gap_x, double gap_y) {
  const double h = 0.75;
  std::vector<scene::Object> objects = {
      block("Supply", "table", make_pose(Vec3(0.0, -1.3, h / 2)), Vec3(0.8, 0.6, h)),
      block("Work", "table", make_pose(Vec3(1.3, 0.0, h / 2)), Vec3(0.6, 0.8, h)),
      block("cube", "block", make_pose(Vec3(0.0, -1.3, h + 0.025)), Vec3(0.05, 0.05, 0.05), "Supply")};
  const Vec3 post(0.05, 0.05, 0.15);
  if (gap_x > 0) objects.push_back(block("post_x", "post", make_pose(Vec3(0.05 + gap_x, -1.3, h + 0.075)), post, "Supply"));
  if (gap_y > 0) objects.push_back(block("post_y", "post", make_pose(Vec3(0.0, -1.3 + 0.05 + gap_y, h + 0.075)), post, "Supply"));
  return cell(objects);
}

constexpr const char* kMoveCube =
    R"([{"op": "STACK", "source": "Supply", "target": "Work", "object_type": "block", "count": 1}])";

// The grasp's jaw axis (the TCP's x) in the world.
Vec3 jaw_axis(const testing::Planned& p) {
  return p.motions[static_cast<std::size_t>(plan::Step::kDescend)].X_W_tcp.linear().col(0);
}

TEST(JawOpening, APostJustOutsideTheOpenJawsLeavesTheGripAsItWas) {
  // 3.6 cm along x (the jaws reach 3.5 cm past the cube there), 2.6 cm along y (2.5 cm).
  const auto s = pick_beside_posts(0.036, 0.026);
  auto layout = testing::apply(kMoveCube, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = testing::plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  EXPECT_NEAR(std::abs(jaw_axis(*p).x()), 1.0, 1e-9) << "the jaws close across the cube's x, as before";
  EXPECT_EQ(testing::first_jaw_or_cell_hit(*p, s, 0.005), "");
}

TEST(JawOpening, TheGripTurnsAQuarterWhereThatSparesANeighbour) {
  // 3 cm along x: the jaws across x would reach into the post; across y they keep 5 mm from it.
  const auto s = pick_beside_posts(0.03, 0.0);
  auto layout = testing::apply(kMoveCube, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = testing::plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  EXPECT_NEAR(std::abs(jaw_axis(*p).y()), 1.0, 1e-9) << "the jaws must close across the cube's y";
  // The cube still ends as the plan says.
  const auto& release = p->motions[static_cast<std::size_t>(plan::Step::kRelease)];
  const Pose X_TO = p->motions[static_cast<std::size_t>(plan::Step::kDescend)].X_W_tcp.inverse(Eigen::Isometry) *
                    p->layout.placements[0].X_W_from;
  EXPECT_TRUE((release.X_W_tcp * X_TO).isApprox(p->layout.placements[0].X_W_to, 1e-9));
  EXPECT_EQ(testing::first_jaw_or_cell_hit(*p, s, 0.005), "");
}

TEST(JawOpening, WhenBothGripsHitANeighbourThePickIsRefusedNamingIt) {
  const auto s = pick_beside_posts(0.02, 0.02);
  auto layout = testing::apply(kMoveCube, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = testing::plan_all(*layout, s);
  ASSERT_FALSE(p) << "both grips reach into a post";
  EXPECT_NE(p.error().message().find("the gripper's jaw would hit post_"), std::string::npos) << p.error().message();
}

}  // namespace
}  // namespace mortar::execute
