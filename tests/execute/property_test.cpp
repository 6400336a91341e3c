// Seeded property test of the execution layer over random cells and primitive programs (the
// planner used directly, no interpreter): every program either yields a trajectory or fails
// with a sentence (half the cells have a post in the way, half a keep-out zone); every emitted
// trajectory keeps every axis within its range, speed and acceleration limits, and no
// configuration along it collides with the cell, enters a keep-out zone, hits the arm itself or
// swings the load into the arm — checked independently of the planner, every 5 ms (≤ 0.5° per joint at the default speed, finer than the planner's 1°/1 cm),
// against boxes shrunk only half as much as the planner's.
// MORTAR_PROPERTY_SAMPLES sets the number of random cells (default 12), MORTAR_SEED the first
// cell's seed (tests/support/property.hpp).
#include <cstdio>
#include <cstdlib>
#include <random>

#include "../support/property.hpp"
#include "exec_fixture.hpp"

namespace mortar::execute {
namespace {

struct Case {
  scene::Scene scene;
  std::string program;
};

Case random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * u(rng); };
  scene::RobotSetup robot;
  robot.X_FT = make_pose(Vec3(0, 0, 0.20));
  std::vector<scene::Object> objects;
  // Two tables around the robot, at least 70° apart.
  const double a1 = between(-kPi, kPi), a2 = a1 + between(deg_to_rad(70), deg_to_rad(290));
  for (int k = 0; k < 2; ++k) {
    const double a = k == 0 ? a1 : a2;
    const double r = between(1.15, 1.45), h = between(0.6, 0.85);
    scene::Object t;
    t.name = k == 0 ? "Supply" : "Work";
    t.type = "table";
    t.size = Vec3(between(0.7, 1.0), between(0.5, 0.7), h);
    t.X_WO = make_pose(Vec3(r * std::cos(a), r * std::sin(a), h / 2), Vec3(0, 0, a + kPi / 2 + between(-0.4, 0.4)));
    objects.push_back(t);
  }
  // Half the cells get a post standing between the tables, for the transfer to get around.
  if (u(rng) < 0.5) {
    const double a = (a1 + a2) / 2 + between(-0.3, 0.3), r = between(1.0, 1.5), h = between(0.9, 1.8);
    scene::Object post;
    post.name = "Post";
    post.type = "post";
    post.size = Vec3(0.15, 0.15, h);
    post.X_WO = make_pose(Vec3(r * std::cos(a), r * std::sin(a), h / 2));
    objects.push_back(post);
  }
  // Bricks of one random kind in a grid on the supply table.
  const Vec3 kinds[3] = {Vec3(0.215, 0.1025, 0.065), Vec3(0.20, 0.10, 0.10), Vec3(0.30, 0.12, 0.08)};
  const Vec3 size = kinds[rng() % 3];
  const scene::Object supply = objects[0];  // a copy: objects grows below
  int n = 0;
  for (int ix = -1; ix <= 1; ++ix) {
    for (int iy = -1; iy <= 1; iy += 2) {
      if (n >= 9) break;
      scene::Object b;
      b.name = "brick_" + std::to_string(++n);
      b.type = "brick";
      b.size = size;
      b.on = supply.name;
      b.mass = 2.0;
      const Vec3 p_T(ix * (size.x() + 0.04), iy * (size.y() / 2 + 0.03), supply.size.z() / 2 + size.z() / 2);
      b.X_WO = supply.X_WO * make_pose(p_T);
      objects.push_back(b);
    }
  }
  const int bricks = n;
  std::string program;
  const char* bonds[2] = {"stack", "running"};
  switch (rng() % 4) {
    case 0: {
      const int layers = 1 + static_cast<int>(rng() % 2), per = 1 + static_cast<int>(rng() % 3);
      program = R"({"op": "WALL", "source": "Supply", "target": "Work", "object_type": "brick", "layers": )" +
                std::to_string(layers) + R"(, "per_layer": )" + std::to_string(per) + R"(, "bond": ")" +
                bonds[rng() % 2] + "\"}";
      break;
    }
    case 1:
      program = R"({"op": "GRID", "source": "Supply", "target": "Work", "object_type": "brick", "rows": 2, "columns": )" +
                std::to_string(1 + rng() % 2) + "}";
      break;
    case 2:
      program = R"({"op": "LINEAR", "source": "Supply", "target": "Work", "object_type": "brick", "count": )" +
                std::to_string(1 + rng() % std::min(4, bricks)) + "}";
      break;
    default:
      program = R"({"op": "STACK", "source": "Supply", "target": "Work", "object_type": "brick", "count": )" +
                std::to_string(1 + rng() % 3) + "}";
  }
  // Half the cells get a keep-out zone (a cabinet people open) between the tables, drawn last so
  // that the cells above are the same with or without it: the transfer must go over or around.
  std::vector<scene::Zone> zones;
  if (u(rng) < 0.5) {
    const double a = (a1 + a2) / 2 + between(-0.3, 0.3), r = between(1.0, 1.5), h = between(0.5, 0.95);
    scene::Zone z;
    z.name = "cabinet";
    z.kind = scene::ZoneKind::kKeepOut;
    z.size = Vec3(0.3, 0.3, h);
    z.X_WZ = make_pose(Vec3(r * std::cos(a), r * std::sin(a), h / 2));
    zones.push_back(z);
  }
  return {scene::Scene("random", robot, objects, zones), "[" + program + "]"};
}

// Supports of a box among `boxes` (independent of the planner's own bookkeeping).
std::vector<int> resting_on(const Box& b, const std::vector<Box>& boxes, int self) {
  std::vector<int> out;
  for (std::size_t j = 0; j < boxes.size(); ++j) {
    if (static_cast<int>(j) != self && std::abs(boxes[j].top_z() - b.bottom_z()) < 0.004 &&
        footprints_overlap(b, boxes[j])) {
      out.push_back(static_cast<int>(j));
    }
  }
  out.push_back(-1);  // the floor, for objects placed on it
  return out;
}

// The first collision along the trajectory, replaying the world state from the layout.
std::string first_collision(const testing::Planned& p, const scene::Scene& s, double dt) {
  const auto geometry = make_geometry(s);
  const robot::Arm arm = plan::make_arm(s);
  CollisionWorld world(s, geometry, 0.0005);
  std::vector<Box> boxes;
  for (const auto& o : s.objects()) boxes.push_back(o.box());
  for (const Segment& seg : p.trajectory.segments) {
    Allowed allowed;
    if (seg.placement >= 0) {
      const plan::Placement& pl = p.layout.placements[static_cast<std::size_t>(seg.placement)];
      const int oi = s.index_of(pl.object);
      const scene::Object& o = s.objects()[static_cast<std::size_t>(oi)];
      if (seg.kind == SegmentKind::kGrasp) {
        world.attach(oi, arm.tcp_pose(seg.path.front()).inverse(Eigen::Isometry) * pl.X_W_from);
      }
      if (seg.kind == SegmentKind::kRelease && world.carried() == oi) {
        world.detach(pl.X_W_to);
        boxes[static_cast<std::size_t>(oi)] = o.box_at(pl.X_W_to);
      }
      if (seg.kind != SegmentKind::kApproach && seg.kind != SegmentKind::kTransfer) allowed.gripper = {oi};
      if (seg.kind == SegmentKind::kLift || seg.kind == SegmentKind::kGrasp) {
        allowed.carried = resting_on(o.box_at(pl.X_W_from), boxes, oi);
      }
      if (seg.kind == SegmentKind::kPlace) allowed.carried = resting_on(o.box_at(pl.X_W_to), boxes, oi);
    }
    for (double t = seg.start;; t += dt) {
      const double tc = std::min(t, seg.start + seg.duration);
      if (auto c = world.check(p.trajectory.at(tc), allowed)) {
        return to_string(seg.kind) + " of " + seg.object + " at " + std::to_string(tc) + " s: " + c->part +
               " hits " + c->obstacle;
      }
      if (t >= seg.start + seg.duration) break;
    }
  }
  return "";
}

// The analytic velocity and acceleration of the timed path, every dt: within every axis's
// limits (the planner aims at 97 % of them and checks the spline between its knots).
std::string analytic_violation(const Trajectory& traj, const robot::RobotModel& model, double speed, double dt) {
  const auto& lim = model.limits();
  for (double t = 0; t <= traj.duration(); t += dt) {
    const robot::Joints v = traj.velocity_at(t), a = traj.acceleration_at(t);
    for (std::size_t j = 0; j < 6; ++j) {
      if (std::abs(v[j]) > speed * lim[j].max_speed * (1 + 1e-6) ||
          std::abs(a[j]) > speed * lim[j].max_acceleration * (1 + 1e-6)) {
        return "A" + std::to_string(j + 1) + " at " + std::to_string(t) + " s: " + std::to_string(v[j]) + " rad/s, " +
               std::to_string(a[j]) + " rad/s^2";
      }
    }
  }
  return "";
}

TEST(ExecuteProperty, EveryTrajectoryIsCollisionFreeAndWithinLimits) {
  const int n = mortar::testing::property_samples(12);
  const std::uint64_t seed = mortar::testing::property_seed(20240917);
  int planned = 0, with_zone = 0, blends = 0;
  for (int k = 0; k < n; ++k) {
    std::mt19937 rng(static_cast<unsigned>(seed) + static_cast<unsigned>(k));  // each cell its own seed
    Case c = random_case(rng);
    SCOPED_TRACE(mortar::testing::trace(seed, k, n) + ": " + c.program);
    auto layout = testing::apply(c.program, c.scene);
    const bool verbose = std::getenv("MORTAR_PROPERTY_VERBOSE") != nullptr;
    if (!layout) {
      if (verbose) std::printf("case %d layout: %s\n", k, layout.error().message().c_str());
      EXPECT_FALSE(layout.error().message().empty());
      continue;
    }
    auto p = testing::plan_all(*layout, c.scene);
    if (!p) {
      if (verbose) std::printf("case %d motion: %s\n", k, p.error().message().c_str());
      EXPECT_FALSE(p.error().message().empty());
      EXPECT_NE(p.error().code(), ErrorCode::kInternal) << p.error().message();
      continue;
    }
    ++planned;
    if (!c.scene.zones().empty()) ++with_zone;
    const Settings settings;
    EXPECT_EQ(testing::limit_violation(p->trajectory, robot::robot_model("kuka_kr60_3"), settings, 0.005), "");
    EXPECT_EQ(analytic_violation(p->trajectory, robot::robot_model("kuka_kr60_3"), settings.speed, 0.005), "");
    EXPECT_EQ(first_collision(*p, c.scene, 0.005), "");
    for (const Segment& s : p->trajectory.segments) {
      blends += s.blend > 0.0;
      // Exact stops where the gripper acts and where the object is set down.
      if (s.kind == SegmentKind::kDescend || s.kind == SegmentKind::kPlace) {
        EXPECT_EQ(s.blend, 0.0);
      }
    }
  }
  std::printf("planned %d of %d random cells (%d with a keep-out zone), %d blends\n", planned, n, with_zone, blends);
  EXPECT_GT(blends, planned) << "the trajectories must pass their via points through blends";
  // Most random cells are buildable: the test must exercise trajectories, not only failures.
  EXPECT_GE(planned, n / 3) << "only " << planned << " of " << n << " random cells planned";
}

}  // namespace
}  // namespace mortar::execute
