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

// A 5 cm cube and a 9 cm cube (wider than the jaws open) on a supply table, put on a work table
// by hand: the small one with a post 10 cm tall `post_gap` beyond its side along the jaws' axis
// (none where 0), the big one 30 cm away from it.
struct TwoCubes {
  scene::Scene scene;
  plan::Layout layout;
};
TwoCubes small_then_big(double post_gap) {
  const double h = 0.75;
  const Vec3 small(0.05, 0.05, 0.05), big(0.09, 0.09, 0.09);
  const Pose X_small_from = make_pose(Vec3(-0.1, -1.3, h + 0.025)), X_big_from = make_pose(Vec3(0.1, -1.3, h + 0.045));
  const Pose X_small_to = make_pose(Vec3(1.3, -0.15, h + 0.025)), X_big_to = make_pose(Vec3(1.3, 0.15, h + 0.045));
  std::vector<scene::Object> objects = {
      block("Supply", "table", make_pose(Vec3(0.0, -1.3, h / 2)), Vec3(0.8, 0.6, h)),
      block("Work", "table", make_pose(Vec3(1.3, 0.0, h / 2)), Vec3(0.6, 0.8, h)),
      block("small_cube", "block", X_small_from, small, "Supply"), block("big_cube", "block", X_big_from, big, "Supply")};
  if (post_gap > 0) {
    const Vec3 at = X_small_to.translation() + Vec3(0.025 + post_gap + 0.025, 0.0, 0.025);
    objects.push_back(block("post", "post", make_pose(at), Vec3(0.05, 0.05, 0.10), "Work"));
  }
  TwoCubes out{cell(objects), {}};
  out.layout.tasks.push_back({"PLACE", "Supply", "Work", "two cubes on Work"});
  out.layout.placements = {{"small_cube", X_small_from, X_small_to, 0}, {"big_cube", X_big_from, X_big_to, 0}};
  return out;
}

// The segments of a placement's object of one kind.
std::vector<const Segment*> segments_of(const testing::Planned& p, const std::string& object, SegmentKind kind) {
  std::vector<const Segment*> out;
  for (const Segment& s : p.trajectory.segments) {
    if (s.object == object && s.kind == kind && s.placement >= 0) out.push_back(&s);
  }
  return out;
}

TEST(JawOpening, AReleaseBesideAPlacedNeighbourOpensOnlyByTheClearanceAndTheWiderPickOpensAbove) {
  // The post 4 cm from the small cube's side: the jaws open for it keep 5 mm from the post; fully
  // open (as the big cube next needs them) they would reach 1.25 cm into it.
  const TwoCubes c = small_then_big(0.04);
  const robot::GripperDescription gd;
  auto p = testing::plan_all(c.layout, c.scene);
  ASSERT_TRUE(p) << p.error().message();
  ASSERT_NEAR(std::abs(jaw_axis(*p).x()), 1.0, 1e-9) << "the jaws close across the small cube's x, toward the post";
  const auto release = segments_of(*p, "small_cube", SegmentKind::kRelease);
  ASSERT_EQ(release.size(), 1u);
  EXPECT_DOUBLE_EQ(release[0]->jaw_opening, gd.opening(0.05, false)) << "the release opens by the clearance only";
  // Before the big cube's approach the arm stops above the small one and the jaws open fully.
  std::vector<const Segment*> dwells;
  for (const Segment* s : segments_of(*p, "big_cube", SegmentKind::kApproach)) {
    if (s->path.size() == 1) dwells.push_back(s);
  }
  ASSERT_EQ(dwells.size(), 1u) << "one stop for the jaws before the big cube's approach";
  EXPECT_DOUBLE_EQ(dwells[0]->jaw_opening, gd.max_opening);
  const Pose X_dwell = plan::make_arm(c.scene).tcp_pose(dwells[0]->path.front());
  EXPECT_GT(X_dwell.translation().z(), c.layout.placements[0].X_W_to.translation().z() + 0.1)
      << "the jaws open above the released cube, clear of the post";
  EXPECT_EQ(testing::first_jaw_or_cell_hit(*p, c.scene, 0.005), "");
}

TEST(JawOpening, AReleaseWithRoomOpensAsWideAsTheNextPickNeedsWithoutAStop) {
  const TwoCubes c = small_then_big(0.0);
  auto p = testing::plan_all(c.layout, c.scene);
  ASSERT_TRUE(p) << p.error().message();
  const auto release = segments_of(*p, "small_cube", SegmentKind::kRelease);
  ASSERT_EQ(release.size(), 1u);
  EXPECT_DOUBLE_EQ(release[0]->jaw_opening, robot::GripperDescription{}.max_opening);
  for (const Segment* s : segments_of(*p, "big_cube", SegmentKind::kApproach)) {
    EXPECT_GT(s->path.size(), 1u) << "no stop before the big cube's approach";
  }
  EXPECT_EQ(testing::first_jaw_or_cell_hit(*p, c.scene, 0.005), "");
}

}  // namespace
}  // namespace mortar::execute
