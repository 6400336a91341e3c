// Speed of the execution layer: FCL collision checks of the KR 60-3 in the paper's wall cell and
// in a cell with a 1,000-brick wall (configurations checked per second), whole-plan trajectory
// generation for both (total time, samples checked per second), and the MuJoCo physics check of
// the paper's wall and timber scenes as a multiple of real time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>

#include "mortar/execute/collision.hpp"
#include "mortar/execute/trajectory.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/plan/planner.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/sim/simulate.hpp"

namespace {

using namespace mortar;

struct Cell {
  scene::Scene scene;
  plan::Layout layout;
  std::vector<plan::Motion> motions;
  execute::Trajectory trajectory;
};

Cell finish(scene::Scene s, plan::Layout layout) {
  auto motions = plan::plan_motions(layout, s, plan::make_arm(s));
  if (!motions) {
    std::fprintf(stderr, "%s\n", motions.error().message().c_str());
    std::abort();
  }
  auto traj = execute::plan_trajectory(layout, s, plan::make_arm(s), *motions);
  if (!traj) {
    std::fprintf(stderr, "%s\n", traj.error().message().c_str());
    std::abort();
  }
  return {std::move(s), std::move(layout), std::move(*motions), std::move(*traj)};
}

Cell paper(const char* file, const char* program) {
  Diagnostics d;
  auto s = scene::load_scene_file(std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/" + file, d);
  if (!s) std::abort();
  auto prog = primitives::parse_program(nlohmann::json::parse(program), *s, d);
  if (!prog) std::abort();
  plan::Layout l;
  for (const auto& p : prog->items) l = plan::apply_primitive(l, p, *s)->layout;
  return finish(std::move(*s), std::move(l));
}

// A 1,000-brick wall: 25 courses of 40 half-scale bricks (0.05 × 0.025 × 0.025 m) laid along a
// low work table in front of the robot, taken from 100 piles of 10 on a supply table, a course of
// piles at a time from the top.
Cell thousand_brick_wall() {
  const Vec3 brick(0.05, 0.025, 0.025);
  std::vector<scene::Object> objects;
  auto table = [](const char* name, const Vec3& size, const Vec3& centre) {
    scene::Object t;
    t.name = name;
    t.type = "table";
    t.size = size;
    t.X_WO = make_pose(centre);
    return t;
  };
  objects.push_back(table("Supply", Vec3(0.8, 0.6, 0.6), Vec3(0.4, -1.2, 0.3)));
  objects.push_back(table("Work", Vec3(2.2, 0.4, 0.5), Vec3(0.0, 1.1, 0.25)));
  plan::Layout layout;
  layout.tasks.push_back({"WALL", "Supply", "Work", "a 25-course wall of 1,000 bricks on Work"});
  std::vector<Pose> to;
  for (int course = 0; course < 25; ++course) {
    for (int k = 0; k < 40; ++k) {
      to.push_back(make_pose(Vec3(-0.975 + 0.05 * k, 1.1, 0.5 + brick.z() * (course + 0.5))));
    }
  }
  // Piles on the supply: 10 × 10 positions, 10 high; picked pile by pile, top first.
  int n = 0;
  std::vector<std::pair<std::string, Pose>> picks;
  for (int ix = 0; ix < 10; ++ix) {
    for (int iy = 0; iy < 10; ++iy) {
      for (int level = 0; level < 10; ++level) {
        scene::Object b;
        b.name = "brick_" + std::to_string(++n);
        b.type = "brick";
        b.size = brick;
        b.mass = 0.06;
        b.X_WO = make_pose(Vec3(0.4 - 0.36 + 0.08 * ix, -1.2 - 0.27 + 0.06 * iy, 0.6 + brick.z() * (level + 0.5)));
        objects.push_back(b);
      }
    }
  }
  // The top course of every pile first, so the gripper never reaches down beside a taller pile.
  for (int level = 9; level >= 0; --level) {
    for (int pile = 0; pile < 100; ++pile) {
      const auto& b = objects[2 + static_cast<std::size_t>(pile * 10 + level)];
      picks.emplace_back(b.name, b.X_WO);
    }
  }
  for (std::size_t i = 0; i < picks.size(); ++i) {
    layout.placements.push_back({picks[i].first, picks[i].second, to[i], 0});
  }
  scene::RobotSetup robot;
  robot.X_FT = make_pose(Vec3(0, 0, 0.20));
  return finish(scene::Scene("1,000-brick wall", robot, std::move(objects)), std::move(layout));
}

const Cell& cell(int which) {
  static std::map<int, std::unique_ptr<Cell>> cells;
  auto& c = cells[which];
  if (!c) {
    c = std::make_unique<Cell>(which == 0   ? paper("brick_wall.json",
                                                    R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])")
                               : which == 1 ? paper("timber_beams.json",
                                                    R"([{"op": "LINEAR", "source": "Stack_1", "target": "Assembly_Table", "object_type": "beam", "count": 5, "spacing": "even", "orientation": "parallel", "start": "left_edge"}])")
                                            : thousand_brick_wall());
  }
  return *c;
}

const char* name_of(int which) { return which == 0 ? "paper wall" : which == 1 ? "paper beams" : "1,000-brick wall"; }

// One configuration check (every robot solid against the cell), the placed objects in place.
void BM_CollisionCheck(benchmark::State& state) {
  const Cell& c = cell(static_cast<int>(state.range(0)));
  const auto geometry = execute::make_geometry(c.scene);
  execute::CollisionWorld world(c.scene, geometry);
  for (const auto& p : c.layout.placements) world.move_object(c.scene.index_of(p.object), p.X_W_to);
  const auto samples = c.trajectory.sample(0.05);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    hits += world.check(samples[i].q).has_value();
    i = (i + 1) % samples.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["objects"] = static_cast<double>(c.scene.objects().size());
  state.SetLabel(std::string(name_of(static_cast<int>(state.range(0)))) + ", items = configurations");
  benchmark::DoNotOptimize(hits);
}
BENCHMARK(BM_CollisionCheck)->Arg(0)->Arg(2)->Unit(benchmark::kMicrosecond);

// Trajectory generation for a whole plan: Cartesian IK tracking, routes, timing, every sample checked.
// Argument 1: 1 with the clearance bounds (the default), 0 with every query exact (the old path).
void BM_PlanTrajectory(benchmark::State& state) {
  const Cell& c = cell(static_cast<int>(state.range(0)));
  const robot::Arm arm = plan::make_arm(c.scene);
  execute::Settings settings;
  settings.clearance_bounds = state.range(1) != 0;
  std::size_t checked = 0;
  double duration = 0;
  for (auto _ : state) {
    auto t = execute::plan_trajectory(c.layout, c.scene, arm, c.motions, settings);
    if (!t) state.SkipWithError(t.error().message().c_str());
    checked += t->checked_samples;
    duration = t->duration();
  }
  state.SetItemsProcessed(static_cast<int64_t>(checked));
  state.counters["placements"] = static_cast<double>(c.layout.placements.size());
  state.counters["checked_per_plan"] = static_cast<double>(checked) / static_cast<double>(state.iterations());
  state.counters["cycle_time_s"] = duration;
  state.SetLabel(std::string(name_of(static_cast<int>(state.range(0)))) +
                 (settings.clearance_bounds ? ", bounds" : ", exact only") + ", items = configurations checked");
}
BENCHMARK(BM_PlanTrajectory)->ArgsProduct({{0, 1}, {1, 0}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlanTrajectory)->ArgsProduct({{2}, {1, 0}})->Iterations(1)->Unit(benchmark::kMillisecond);

// A lower bound on the time of a trajectory's own path, computed apart from its timing: each
// segment at least as long as its bottleneck axis needs to cover that axis's travel (the sum of
// its |Δq| along the segment) at full speed and acceleration, from rest where the segment starts
// at rest and to rest where it ends at rest; plus the gripper's dwells.
double axis_time(double d, double v, double a, int rests) {
  if (rests == 0) return d / v;
  const double ramp = v * v / a * (rests == 2 ? 1.0 : 0.5);  // travel spent speeding up and slowing down
  if (d >= ramp) return d / v + (rests == 2 ? v / a : v / (2 * a));
  return rests == 2 ? 2 * std::sqrt(d / a) : std::sqrt(2 * d / a);
}

double lower_bound(const execute::Trajectory& t, const robot::RobotModel& model, double speed) {
  double total = 0;
  const auto& segs = t.segments;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto& s = segs[i];
    if (s.run < 0) {
      total += s.duration;  // the gripper
      continue;
    }
    const bool rest_in = i == 0 || segs[i - 1].run != s.run;
    const bool rest_out = i + 1 == segs.size() || segs[i + 1].run != s.run;
    double seg = 0;
    for (std::size_t j = 0; j < 6; ++j) {
      double d = 0;
      for (std::size_t k = 1; k < s.path.size(); ++k) d += std::abs(s.path[k][j] - s.path[k - 1][j]);
      seg = std::max(seg, axis_time(d, speed * model.limits()[j].max_speed, speed * model.limits()[j].max_acceleration,
                                    int(rest_in) + int(rest_out)));
    }
    total += seg;
  }
  return total;
}

// A floor under any path between the same exact stops, for comparison with the bound above (it
// does not replace it): from one stop to the next, the axis with the longest way needs at least
// the time to cover |q_end − q_start| from rest to rest at full speed and acceleration (the last
// retreat, which the move home continues, from rest only); plus the gripper's dwells. No blend, path or time law can beat it while the arm stops where it does.
double stop_to_stop_floor(const execute::Trajectory& t, const robot::RobotModel& model, double speed) {
  double total = 0;
  const auto& segs = t.segments;
  for (std::size_t i = 0; i < segs.size();) {
    if (segs[i].run < 0) {
      total += segs[i].duration;
      ++i;
      continue;
    }
    std::size_t last = i;
    while (last + 1 < segs.size() && segs[last + 1].run == segs[i].run) ++last;
    const auto& a = segs[i].path.front();
    const auto& b = segs[last].path.back();
    double run = 0;
    for (std::size_t j = 0; j < 6; ++j) {
      run = std::max(run, axis_time(std::abs(b[j] - a[j]), speed * model.limits()[j].max_speed,
                                    speed * model.limits()[j].max_acceleration, segs[last].blend > 0.0 ? 1 : 2));
    }
    total += run;
    i = last + 1;
  }
  return total;
}

// Cycle time per object of the paper's scenes at a speed setting (argument 1, in %): the timed
// trajectory, the lower bound of its path, and their ratio; and the stop-to-stop floor.
void BM_CycleTime(benchmark::State& state) {
  const Cell& c = cell(static_cast<int>(state.range(0)));
  const robot::Arm arm = plan::make_arm(c.scene);
  execute::Settings settings;
  settings.speed = static_cast<double>(state.range(1)) / 100.0;
  execute::Trajectory t;
  for (auto _ : state) {
    auto made = execute::plan_trajectory(c.layout, c.scene, arm, c.motions, settings);
    if (!made) {
      state.SkipWithError(made.error().message().c_str());
      return;
    }
    t = std::move(*made);
  }
  double cycles = 0;
  for (const auto& cy : t.cycles) cycles += cy.duration;
  const double n = static_cast<double>(t.cycles.size());
  // The bound of the same stretch as the cycles: every segment of a placement.
  execute::Trajectory placed = t;
  placed.segments.clear();
  for (const auto& s : t.segments) {
    if (s.placement >= 0 && s.kind != execute::SegmentKind::kHome) placed.segments.push_back(s);
  }
  const double bound = lower_bound(placed, c.scene.robot_model(), settings.speed);
  int blended = 0, exact = 0;
  for (const auto& s : t.segments) (s.run < 0 ? exact : s.blend > 0 ? blended : exact) += s.run < 0 ? 0 : 1;
  state.counters["per_object_s"] = cycles / n;
  state.counters["bound_per_object_s"] = bound / n;
  state.counters["x_bound"] = cycles / bound;
  state.counters["floor_per_object_s"] = stop_to_stop_floor(placed, c.scene.robot_model(), settings.speed) / n;
  state.counters["total_s"] = t.duration();
  state.counters["blends"] = blended;
  state.counters["stops"] = exact;
  state.SetLabel(std::string(name_of(static_cast<int>(state.range(0)))) + " at " + std::to_string(state.range(1)) + " %");
}
BENCHMARK(BM_CycleTime)->Args({0, 30})->Args({0, 100})->Args({1, 30})->Args({1, 100})->Unit(benchmark::kMillisecond);

// The physics check of a whole plan: simulated seconds per wall-clock second.
void BM_PhysicsCheck(benchmark::State& state) {
  const Cell& c = cell(static_cast<int>(state.range(0)));
  double simulated = 0, wall = 0;
  for (auto _ : state) {
    auto r = sim::simulate(c.scene, c.layout, c.trajectory);
    if (!r || !r->ok) state.SkipWithError("the physics check failed");
    simulated += r->simulated;
    wall += r->wall;
  }
  state.counters["simulated_s"] = simulated / static_cast<double>(state.iterations());
  state.counters["x_real_time"] = simulated / wall;
  state.SetLabel(name_of(static_cast<int>(state.range(0))));
}
BENCHMARK(BM_PhysicsCheck)->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace
