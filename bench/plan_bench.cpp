// Speed of the language-to-plan path: interpret + plan the paper's wall (the paper reports 8 s
// for generation with an LLM), and the symbolic planner on walls of 100 to 10,000 bricks.
#include <benchmark/benchmark.h>

#include "mortar/interpret/interpreter.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/plan/planner.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"

namespace {

using namespace mortar;

scene::Scene load(const char* name) {
  Diagnostics d;
  auto s = scene::load_scene_file(std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/" + name, d);
  if (!s) std::abort();
  return std::move(*s);
}

void BM_InterpretAndPlanPaperWall(benchmark::State& state) {
  const scene::Scene scene = load("brick_wall.json");
  for (auto _ : state) {
    session::Session s(scene);
    const auto& t = s.say("Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.");
    if (t.status != session::Status::kOk) state.SkipWithError("the paper's wall did not plan");
    benchmark::DoNotOptimize(s.plan().motions.data());
  }
  state.SetItemsProcessed(state.iterations() * 54);
  state.SetLabel("items = motions");
}
BENCHMARK(BM_InterpretAndPlanPaperWall)->Unit(benchmark::kMillisecond);

// The same without the execution layer (trajectories, collision checks): language to a
// checked layout and its 54 IK-solved motions, the spine of issue 2.
void BM_InterpretAndPlanPaperWallNoTrajectory(benchmark::State& state) {
  const scene::Scene scene = load("brick_wall.json");
  interpret::BuiltinInterpreter interpreter;
  interpret::Context ctx;
  ctx.scene = &scene;
  const auto arm = plan::make_arm(scene);
  for (auto _ : state) {
    const auto in = interpreter.interpret(
        "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.", ctx);
    const auto* prog = in.kind == interpret::Interpretation::Kind::kProgram ? &in.program : nullptr;
    if (!prog || prog->items.empty()) {
      state.SkipWithError("the paper's sentence did not interpret");
      break;
    }
    auto a = plan::apply_primitive(plan::Layout{}, prog->items.front(), scene);
    auto ok = plan::check_layout(a->layout, scene);
    auto m = plan::plan_motions(a->layout, scene, arm);
    if (!ok || !m || m->size() != 54) state.SkipWithError("the paper's wall did not plan");
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * 54);
  state.SetLabel("items = motions");
}
BENCHMARK(BM_InterpretAndPlanPaperWallNoTrajectory)->Unit(benchmark::kMillisecond);

void BM_InterpretAndPlanPaperBeams(benchmark::State& state) {
  const scene::Scene scene = load("timber_beams.json");
  for (auto _ : state) {
    session::Session s(scene);
    const auto& t = s.say("Place 5 timber beams from Stack_1 onto Assembly_Table. Line them up parallel, evenly spaced, starting from the left edge.");
    if (t.status != session::Status::kOk) state.SkipWithError("the paper's beams did not plan");
  }
  state.SetItemsProcessed(state.iterations() * 30);
}
BENCHMARK(BM_InterpretAndPlanPaperBeams)->Unit(benchmark::kMillisecond);

// A supply pallet with n bricks in one layer and a work slab long enough for the wall.
scene::Scene big_scene(int n, int per_layer) {
  std::vector<scene::Object> objs;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  const double pitch = 0.25;
  scene::Object pallet{"Pallet", "pallet", Vec3(side * pitch, side * pitch, 0.5),
                       make_pose(Vec3(0, -(side * pitch) / 2 - 1, 0.25)), "", "", "", "", {}, {}};
  scene::Object slab{"Slab", "table", Vec3(per_layer * 0.215 + 1, 1, 0.5), make_pose(Vec3(0, 1.5, 0.25)), "", "", "", "", {}, {}};
  objs.push_back(pallet);
  objs.push_back(slab);
  for (int i = 0; i < n; ++i) {
    const double x = -side * pitch / 2 + pitch * (i % side + 0.5), y = -side * pitch / 2 + pitch * (i / side + 0.5);
    objs.push_back({"brick_" + std::to_string(i + 1), "brick", Vec3(0.215, 0.1025, 0.065),
                    pallet.X_WO * make_pose(Vec3(x, y, 0.25 + 0.0325)), "Pallet", "red", "", "", {}, {}});
  }
  return scene::Scene("big", scene::RobotSetup{}, objs);
}

// Symbolic planning only (placements + every geometry check): a wall this size is far out of
// the arm's reach, so IK is measured by the robot benchmarks instead.
void BM_PlanLargeWall(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int per_layer = std::max(1, static_cast<int>(std::sqrt(n)));
  const scene::Scene scene = big_scene(n, per_layer);
  primitives::Wall w;
  w.source = "Pallet";
  w.target = "Slab";
  w.layers = n / per_layer;
  w.per_layer = per_layer;
  for (auto _ : state) {
    auto a = plan::apply_primitive(plan::Layout{}, w, scene);
    if (!a) {
      state.SkipWithError(a.error().message().c_str());
      break;
    }
    auto ok = plan::check_layout(a->layout, scene);
    if (!ok) {
      state.SkipWithError(ok.error().message().c_str());
      break;
    }
    benchmark::DoNotOptimize(a->layout.placements.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.SetComplexityN(n);
}
BENCHMARK(BM_PlanLargeWall)->Arg(100)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond)->Complexity();

// Motions + IK for every brick of walls that the arm can reach, per motion.
void BM_PlanMotionsPaperWall(benchmark::State& state) {
  const scene::Scene scene = load("brick_wall.json");
  primitives::Wall w;
  w.source = "Table_1";
  w.target = "Table_2";
  w.layers = 3;
  w.per_layer = 3;
  auto a = plan::apply_primitive(plan::Layout{}, w, scene);
  const auto arm = plan::make_arm(scene);
  for (auto _ : state) {
    auto m = plan::plan_motions(a->layout, scene, arm);
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * 54);
}
BENCHMARK(BM_PlanMotionsPaperWall)->Unit(benchmark::kMicrosecond);

}  // namespace
