// Verifies plan_trajectory() on the paper's scenes and on scenes that must fail: collision-free,
// within the KR 60-3's axis limits (datasheet speeds, Settings accelerations) at every sample,
// continuous, through the planner's keyframes, and the words of the failures.
#include <cmath>

#include "exec_fixture.hpp"

namespace mortar::execute {
namespace {

using testing::apply;
using testing::load_data;
using testing::load_example;
using testing::plan_all;

double max_diff(const robot::Joints& a, const robot::Joints& b) {
  double d = 0;
  for (std::size_t j = 0; j < 6; ++j) d = std::max(d, std::abs(a[j] - b[j]));
  return d;
}

void expect_good(const testing::Planned& p) {
  const Settings settings;
  EXPECT_EQ(testing::limit_violation(p.trajectory, robot::robot_model("kuka_kr60_3"), settings), "");
  // Through every keyframe of the plan, in order: its programmed point (a via point the arm
  // blends past, or an exact stop it reaches).
  std::size_t k = 0;
  for (const Segment& seg : p.trajectory.segments) {
    if (k < p.motions.size() && max_diff(seg.target, p.motions[k].joints) < 1e-9) ++k;
    if (seg.blend == 0.0) {
      EXPECT_LT(max_diff(seg.path.back(), seg.target), 1e-9) << "an exact stop off its point";
    }
  }
  EXPECT_EQ(k, p.motions.size()) << "the trajectory misses keyframe " << k;
  // Segments follow each other without gaps, and positions without jumps.
  double t = 0;
  for (std::size_t i = 0; i < p.trajectory.segments.size(); ++i) {
    const Segment& s = p.trajectory.segments[i];
    EXPECT_NEAR(s.start, t, 1e-9);
    t = s.start + s.duration;
    if (i > 0) {
      EXPECT_LT(max_diff(p.trajectory.segments[i - 1].path.back(), s.path.front()), 1e-9) << "jump before segment " << i;
    }
  }
  // Cycle times add up to at most the whole (the move home is in no cycle).
  double sum = 0;
  for (const auto& c : p.trajectory.cycles) sum += c.duration;
  EXPECT_EQ(p.trajectory.cycles.size(), p.layout.placements.size());
  EXPECT_LE(sum, p.trajectory.duration() + 1e-9);
  EXPECT_GT(p.trajectory.checked_samples, 100u);
}

TEST(Trajectory, PaperWallIsCollisionFreeAndWithinLimits) {
  const auto s = load_example("brick_wall.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  expect_good(*p);
  EXPECT_EQ(p->trajectory.cycles.size(), 9u);
}

TEST(Trajectory, PaperBeamsAreCollisionFreeAndWithinLimits) {
  const auto s = load_example("timber_beams.json");
  auto layout = apply(testing::kPaperBeams, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  expect_good(*p);
  EXPECT_EQ(p->trajectory.cycles.size(), 5u);
}

TEST(Trajectory, ViaPointsAreBlendedAndTheArmStopsWhereTheGripperActs) {
  const auto s = load_example("brick_wall.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout);
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p);
  const auto& segs = p->trajectory.segments;
  int blends = 0;
  for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
    const Segment& g = segs[i];
    const double end = g.start + g.duration;
    double speed = 0;
    for (double v : p->trajectory.velocity_at(end - 1e-9)) speed = std::max(speed, std::abs(v));
    if (g.kind == SegmentKind::kDescend || g.kind == SegmentKind::kPlace) {
      EXPECT_EQ(g.blend, 0.0) << "the gripper acts after " << to_string(g.kind);
      EXPECT_LT(speed, 1e-3) << to_string(g.kind) << " of " << g.object << " must end at rest";
    } else if (g.run >= 0) {
      EXPECT_GT(g.blend, 0.0) << to_string(g.kind) << " of " << g.object << " should pass its via point";
      EXPECT_GT(speed, 0.01) << to_string(g.kind) << " of " << g.object << " stops at its via point";
      ++blends;
    }
  }
  EXPECT_GE(blends, 4 * 9);
}

// The rule for the lines at the stops: within Settings::straight_lead of the grasp or the place
// (descending onto it, lifting off it), the TCP is on the vertical line through it at every
// timed sample; and a blend's TCP stays within its radius of the via point.
TEST(Trajectory, LoadsLeaveAndReachTheirStopsStraightAndBlendsStayWithinTheirRadius) {
  for (const char* file : {"brick_wall.json", "timber_beams.json"}) {
    SCOPED_TRACE(file);
    const auto s = load_example(file);
    auto layout = apply(std::string(file) == "brick_wall.json" ? testing::kPaperWall : testing::kPaperBeams, s);
    ASSERT_TRUE(layout);
    auto p = plan_all(*layout, s);
    ASSERT_TRUE(p);
    const robot::Arm arm = plan::make_arm(s);
    const Settings settings;
    const auto& segs = p->trajectory.segments;
    int on_line = 0;
    for (std::size_t i = 1; i + 1 < segs.size(); ++i) {
      const Segment& g = segs[i];
      // The stop this line leaves or reaches: the dwell before a lift or retreat, the end of a
      // descent or set-down.
      const bool leaves = segs[i - 1].run < 0, reaches = segs[i + 1].run < 0;
      if (!g.cartesian || (!leaves && !reaches)) continue;
      const Vec3 stop = arm.tcp_pose(leaves ? segs[i - 1].target : g.target).translation();
      for (double t = g.start; t <= g.start + g.duration; t += 0.002) {
        const Vec3 x = arm.tcp_pose(p->trajectory.at(t)).translation();
        const double above = x.z() - stop.z();
        if ((x - stop).norm() > settings.straight_lead - 1e-4) continue;
        ++on_line;
        EXPECT_GT(above, -1e-4) << "at " << t << " s, below the stop";
        EXPECT_LT(std::hypot(x.x() - stop.x(), x.y() - stop.y()), 1e-3)
            << "at " << t << " s, " << above << " m above the stop of " << to_string(g.kind) << " of " << g.object
            << ", off its vertical line";
      }
    }
    EXPECT_GT(on_line, 100);
    // Blends: between the middles of the blends on either side of a via point, the TCP is
    // either on a piece or within the blend's radius of the point (never further off the path).
    for (std::size_t i = 0; i + 1 < segs.size(); ++i) {
      const Segment& g = segs[i];
      if (g.blend <= 0.0) continue;
      const Vec3 via = arm.tcp_pose(g.target).translation();
      double nearest = 1e9;
      for (double t = g.start; t <= g.start + g.duration + segs[i + 1].duration; t += 0.002) {
        nearest = std::min(nearest, (arm.tcp_pose(p->trajectory.at(t)).translation() - via).norm());
      }
      EXPECT_LT(nearest, g.blend) << to_string(g.kind) << " of " << g.object << ": the blend passes further off";
      EXPECT_GT(nearest, 0.1 * g.blend) << to_string(g.kind) << " of " << g.object << ": no corner was cut";
    }
  }
}

TEST(Trajectory, WithoutBlendRadiiEveryViaPointIsAnExactStop) {
  const auto s = load_example("brick_wall.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout);
  Settings exact;
  exact.blend_radii.clear();
  auto blended = plan_all(*layout, s);
  auto stopped = plan_all(*layout, s, exact);
  ASSERT_TRUE(blended && stopped);
  for (const Segment& g : stopped->trajectory.segments) EXPECT_EQ(g.blend, 0.0);
  EXPECT_EQ(testing::limit_violation(stopped->trajectory, robot::robot_model("kuka_kr60_3"), exact), "");
  EXPECT_LT(blended->trajectory.duration(), stopped->trajectory.duration());
  // Deterministic: the same plan twice is the same trajectory.
  auto again = plan_all(*layout, s);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->trajectory.duration(), blended->trajectory.duration());
  EXPECT_EQ(again->trajectory.checked_samples, blended->trajectory.checked_samples);
}

TEST(Trajectory, InsideAReducedSpeedZoneTheTcpKeepsItsSpeed) {
  const auto base = load_example("brick_wall.json");
  scene::Zone zone;
  zone.name = "operator";
  zone.kind = scene::ZoneKind::kReducedSpeed;
  zone.X_WZ = base.find("Table_2")->X_WO;
  zone.size = Vec3(1.2, 1.2, 1.6);
  zone.max_tcp_speed = 0.25;
  const scene::Scene s(base.name(), base.robot(), base.objects(), {zone});
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout);
  Settings fast;
  fast.speed = 1.0;
  auto p = plan_all(*layout, s, fast);
  ASSERT_TRUE(p) << p.error().message();
  const robot::Arm arm = plan::make_arm(s);
  const double dt = 0.002;
  int inside = 0;
  double fastest_outside = 0;
  for (double t = dt; t <= p->trajectory.duration(); t += dt) {
    const Vec3 a = arm.tcp_pose(p->trajectory.at(t - dt)).translation(), b = arm.tcp_pose(p->trajectory.at(t)).translation();
    const double v = (b - a).norm() / dt;
    if (zone.contains(a) && zone.contains(b)) {
      ++inside;
      EXPECT_LE(v, 0.25 * 1.02) << "at " << t << " s";
    } else {
      fastest_outside = std::max(fastest_outside, v);
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(fastest_outside, 0.5);  // the cap is the zone's, not everywhere
  bool flagged = false;
  for (const Segment& g : p->trajectory.segments) flagged = flagged || (g.max_tcp_speed == 0.25 && g.zone == "operator");
  EXPECT_TRUE(flagged);
}

TEST(Trajectory, FasterSettingGivesShorterCycles) {
  const auto s = load_example("brick_wall.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout);
  Settings fast;
  fast.speed = 0.8;
  auto slow = plan_all(*layout, s);
  auto quick = plan_all(*layout, s, fast);
  ASSERT_TRUE(slow && quick);
  EXPECT_LT(quick->trajectory.duration(), slow->trajectory.duration());
  EXPECT_EQ(testing::limit_violation(quick->trajectory, robot::robot_model("kuka_kr60_3"), fast), "");
}

TEST(Trajectory, SpeedOutsideItsRangeIsAUsageError) {
  const auto s = load_example("brick_wall.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout);
  Settings bad;
  bad.speed = 1.5;
  auto p = plan_all(*layout, s, bad);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code(), ErrorCode::kUsage);
  EXPECT_NE(p.error().message().find("speed"), std::string::npos);
}

TEST(Trajectory, SamplesCoverTheWholeDuration) {
  const auto s = load_example("timber_beams.json");
  auto layout = apply(testing::kPaperBeams, s);
  ASSERT_TRUE(layout);
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p);
  const auto samples = p->trajectory.sample(0.05);
  ASSERT_GT(samples.size(), 10u);
  EXPECT_DOUBLE_EQ(samples.front().t, 0.0);
  EXPECT_NEAR(samples.back().t, p->trajectory.duration(), 1e-9);
  EXPECT_LT(max_diff(samples.front().q, robot::robot_model("kuka_kr60_3").home()), 1e-12);
  EXPECT_LT(max_diff(samples.back().q, robot::robot_model("kuka_kr60_3").home()), 1e-12);
  const auto j = trajectory_to_json(p->trajectory, 0.05);
  EXPECT_EQ(j["samples"].size(), samples.size());
  EXPECT_EQ(j["samples"][0]["joints_deg"].size(), 6u);
  const auto c = cycle_times_to_json(p->trajectory);
  EXPECT_EQ(c["placements"].size(), 5u);
  EXPECT_GT(c["total_s"].get<double>(), 0.0);
}

// A wall on the work table, fenced in by a tall screen between the robot and the table: no
// route over or around it exists within the arm's reach.
// Axis 1 must turn the long way from the bricks behind the robot to the table in front, past a
// rack as tall as the arm works: only folded into the home posture does the arm clear it. With
// no raised routes allowed, the fold is the route that is left.
TEST(Trajectory, ArmFoldsIntoTheHomePostureToTurnPastATallRack) {
  const auto s = load_data("execute_rack_beside_robot.json");
  auto layout = apply(R"([{"op": "LINEAR", "source": "Low_Table", "target": "Table_2", "object_type": "brick",
                           "count": 4, "spacing": "even"}])", s);
  ASSERT_TRUE(layout) << layout.error().message();
  Settings direct_only;
  direct_only.extra_heights = {0.0};
  auto p = plan_all(*layout, s, direct_only);
  ASSERT_TRUE(p) << p.error().message();
  expect_good(*p);
  // Somewhere it passes through the home posture (axes 2-6) away from axis 1's home.
  const robot::Joints home = robot::robot_model("kuka_kr60_3").home();
  bool folded = false;
  for (const Segment& seg : p->trajectory.segments) {  // a via point's programmed configuration
    double d = 0;
    for (std::size_t j = 1; j < 6; ++j) d = std::max(d, std::abs(seg.target[j] - home[j]));
    folded = folded || (d < 1e-9 && std::abs(seg.target[0] - home[0]) > 0.5);
  }
  EXPECT_TRUE(folded) << "no configuration in the home posture with axis 1 turned";
  // And the default routes (raised ones first) give a plan that is as good.
  auto d = plan_all(*layout, s);
  ASSERT_TRUE(d) << d.error().message();
  expect_good(*d);
}

// Small blocks laid in a grid beside a taller block that stays: the gripper's jaws are wider
// than a small block, so the grid keeps them clear of the taller one, and every set-down is free.
TEST(Trajectory, SmallBlocksLaidBesideATallerOneLeaveRoomForTheJaws) {
  const auto s = load_data("execute_blocks_beside_tall.json");
  auto layout = apply(R"([{"op": "GRID", "source": "Bench", "target": "Bench", "rows": 2, "columns": 3,
                           "objects": ["block_1", "block_2", "block_3", "block_4", "block_5", "block_6"]}])", s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  expect_good(*p);
}

// All seven blocks, the tall one among them, in a row block on the bench they stand on.
TEST(Trajectory, MixedHeightBlocksRearrangedOnTheirBenchAreSetDownInAnOrderTheJawsClear) {
  const auto s = load_data("execute_blocks_beside_tall.json");
  auto layout = apply(R"([{"op": "PLACE", "source": "Bench", "target": "Bench", "object_type": "block", "count": 7,
                           "anchor": "front_side"}])", s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  expect_good(*p);
}

TEST(Trajectory, ObstacleTheArmCannotGetAroundIsInfeasibleWithASentence) {
  const auto s = load_data("execute_blocked_by_screen.json");
  auto layout = apply(testing::kPaperWall, s);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = plan_all(*layout, s);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code(), ErrorCode::kInfeasible);
  const std::string& m = p.error().message();
  EXPECT_NE(m.find("brick_"), std::string::npos) << m;
  EXPECT_NE(m.find("would hit Screen"), std::string::npos) << m;
  EXPECT_EQ(p.error().subject().rfind("brick_", 0), 0u) << m;
}

}  // namespace
}  // namespace mortar::execute
