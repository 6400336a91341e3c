#pragma once
// Shared set-up for execution tests: scenes (examples/ and tests/data/), programs applied with
// the planner directly (no interpreter), and independent checks of an emitted trajectory.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "mortar/execute/collision.hpp"
#include "mortar/execute/trajectory.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/plan/planner.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::execute::testing {

// examples/scenes/<name> and tests/data/<name>, through the one loader (tests/support/scenes.hpp).
using mortar::testing::load_data;
using mortar::testing::load_example;

// Applies a JSON program to an empty layout and checks it; failures come back as the error.
inline Expected<plan::Layout> apply(const std::string& program, const scene::Scene& s,
                                    bool check = true) {
  Diagnostics d;
  auto prog = primitives::parse_program(nlohmann::json::parse(program), s, d);
  if (!prog) return Error(ErrorCode::kBadInput, d.joined());
  plan::Layout l;
  for (const auto& p : prog->items) {
    auto a = plan::apply_primitive(l, p, s);
    if (!a) return a.error();
    l = a->layout;
  }
  if (check) {
    if (auto ok = plan::check_layout(l, s); !ok) return ok.error();
  }
  return l;
}

struct Planned {
  plan::Layout layout;
  std::vector<plan::Motion> motions;
  Trajectory trajectory;
};

// Layout → motions → trajectory; the first failure comes back.
inline Expected<Planned> plan_all(const plan::Layout& layout, const scene::Scene& s,
                                  const Settings& settings = {}) {
  auto motions = plan::plan_motions(layout, s, plan::make_arm(s));
  if (!motions) return motions.error();
  auto traj = plan_trajectory(layout, s, plan::make_arm(s), *motions, settings);
  if (!traj) return traj.error();
  return Planned{layout, std::move(*motions), std::move(*traj)};
}

inline const char* kPaperWall =
    R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])";
inline const char* kPaperBeams =
    R"([{"op": "LINEAR", "source": "Stack_1", "target": "Assembly_Table", "object_type": "beam", "count": 5,
         "spacing": "even", "orientation": "parallel", "start": "left_edge"}])";

// Every sample of the trajectory within the position, speed and acceleration limits (times the
// speed setting, with `tol` relative slack), checked by finite differences of positions taken
// every `dt` and by the analytic velocity. Returns "" or the first violation in words.
inline std::string limit_violation(const Trajectory& traj, const robot::RobotModel& model,
                                   const Settings& settings, double dt = 0.005, double tol = 0.02) {
  const auto& lim = model.limits();
  const double T = traj.duration();
  robot::Joints prev = traj.at(0.0), prev_v{};
  for (double t = dt; t <= T + 1e-12; t += dt) {
    const robot::Joints q = traj.at(t);
    const robot::Joints va = traj.velocity_at(t);
    robot::Joints v{};
    for (std::size_t j = 0; j < 6; ++j) {
      char buf[200];
      if (q[j] < lim[j].min - 1e-9 || q[j] > lim[j].max + 1e-9) {
        std::snprintf(buf, sizeof buf, "A%zu at %.3f s is %.3f rad, outside its range", j + 1, t, q[j]);
        return buf;
      }
      v[j] = (q[j] - prev[j]) / dt;
      const double vmax = settings.speed * lim[j].max_speed * (1 + tol);
      if (std::abs(v[j]) > vmax || std::abs(va[j]) > vmax) {
        std::snprintf(buf, sizeof buf, "A%zu at %.3f s moves at %.4f rad/s (analytic %.4f) > %.4f", j + 1, t,
                      v[j], va[j], vmax);
        return buf;
      }
      const double a = (v[j] - prev_v[j]) / dt;
      const double amax = settings.speed * lim[j].max_acceleration * (1 + tol);
      if (t > 1.5 * dt && std::abs(a) > amax) {
        std::snprintf(buf, sizeof buf, "A%zu at %.3f s accelerates at %.4f rad/s^2 > %.4f", j + 1, t, a, amax);
        return buf;
      }
    }
    prev = q;
    prev_v = v;
  }
  return "";
}

}  // namespace mortar::execute::testing
