#include "mortar/studio/views.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

#include "mortar/core/pose.hpp"
#include "mortar/execute/trajectory.hpp"
#include "mortar/robot/geometry.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/plan_json.hpp"

namespace mortar::studio {

using nlohmann::json;

json turn_view(const session::Turn& turn, const scene::Scene& scene) {
  json j = session::turn_to_json(turn, session::Plan{}, scene);
  j.erase("placements");
  j.erase("motions");
  j.erase("robot");
  return j;
}

namespace {

// What identifies a plan's trajectory: its timing, every segment's kind, timing and the
// configurations at its start, middle and end. A plan's trajectory never changes once made (a
// new turn or an undo brings another plan), so equal fingerprints mean equal JSON.
std::uint64_t fingerprint(const execute::Trajectory& t) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  auto mix_value = [&mix](const auto& v) { mix(&v, sizeof v); };
  mix_value(t.speed);
  mix_value(t.checked_samples);
  mix_value(t.segments.size());
  for (const execute::Segment& s : t.segments) {
    mix_value(s.kind);
    mix_value(s.placement);
    mix(s.object.data(), s.object.size());
    mix_value(s.gripper_closed);
    mix_value(s.cartesian);
    mix_value(s.start);
    mix_value(s.duration);
    mix_value(s.blend);
    mix_value(s.path.size());
    if (!s.path.empty()) {
      mix_value(s.path.front());
      mix_value(s.path[s.path.size() / 2]);
      mix_value(s.path.back());
    }
  }
  return h;
}

// x to the nearest multiple of `unit` (10⁻ⁿ), as the double nearest that decimal, so the JSON
// prints it in its few digits.
double rounded(double x, double unit) {
  const double per = std::round(1.0 / unit);
  return std::round(x * per) / per + 0.0;  // + 0.0: no "-0"
}

// [deg] how far the page's straight line (in time) between kept waypoints may pass from a dropped one.
constexpr double kThinTolerance = 0.035;
// [deg] the same for a plan of more than kLargePlan segments (a 1,000-brick wall, whose view is
// metres wide): half a degree, so that its answer stays a few megabytes.
constexpr double kLargePlanTolerance = 0.5;
constexpr std::size_t kLargePlan = 2000;
// [s] the timed path is sampled this often before thinning.
constexpr double kSamplePeriod = 0.005;

// The page's cubic in time between two kept waypoints (positions and velocities at both ends).
double hermite(double p0, double v0, double p1, double v1, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * h * v0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * h * v1;
}

// Which waypoints of a segment to keep: both ends, and in between only those the page's cubic
// between their kept neighbours misses by more than kThinTolerance in some joint
// (Douglas–Peucker). A cubic in time is exact on a stretch of constant acceleration, so a joint
// move keeps little more than the points where its acceleration changes.
void keep_between(const std::vector<robot::Joints>& path, const std::vector<robot::Joints>& vel, const std::vector<double>& t,
                  std::size_t a, std::size_t b, double tolerance, std::vector<bool>& keep) {
  if (b <= a + 1) return;
  double worst = 0;
  std::size_t at = a;
  const double h = t[b] - t[a];
  for (std::size_t i = a + 1; i < b; ++i) {
    const double u = h > 0 ? (t[i] - t[a]) / h : 0.0;
    for (std::size_t j = 0; j < path[i].size(); ++j) {
      const double line = hermite(path[a][j], vel[a][j], path[b][j], vel[b][j], h, u);
      const double off = std::abs(rad_to_deg(path[i][j] - line));
      if (off > worst) { worst = off; at = i; }
    }
  }
  if (worst <= tolerance) return;
  keep[at] = true;
  keep_between(path, vel, t, a, at, tolerance, keep);
  keep_between(path, vel, t, at, b, tolerance, keep);
}

// The trajectory as the page plays it, compactly: each segment with its thinned waypoints and
// the time the arm passes each, its joints and their speeds (the timed, blended path sampled every
// 5 ms, then thinned), instead of samples every 20 ms. The page interpolates each joint by the
// cubic in time through the two waypoints around t; a segment's end is its last waypoint exactly.
json compact_trajectory_json(const execute::Trajectory& t) {
  json segments = json::array();
  double last_jaw = 0.0;
  const double tolerance = t.segments.size() > kLargePlan ? kLargePlanTolerance : kThinTolerance;
  for (const execute::Segment& seg : t.segments) {
    json times = json::array(), q = json::array();
    json qd = json::array();
    std::vector<robot::Joints> path, vel;
    std::vector<double> at;
    if (seg.run >= 0 && seg.duration > 0) {
      // Samples in time, fine enough that the line between two of them follows the speed-ups.
      const auto n = static_cast<std::size_t>(std::ceil(seg.duration / kSamplePeriod));
      for (std::size_t k = 0; k <= n; ++k) {
        const double tk = k == n ? seg.start + seg.duration : seg.start + static_cast<double>(k) * seg.duration / static_cast<double>(n);
        path.push_back(t.at(tk));
        // Inside the segment at its ends, so a blend's middle keeps its speed.
        vel.push_back(t.velocity_at(std::clamp(tk, seg.start + 1e-9, seg.start + seg.duration - 1e-9)));
        at.push_back(tk);
      }
      path.back() = seg.path.back();
    }
    if (path.empty()) {
      path.push_back(seg.path.back());
      vel.push_back(robot::Joints{});
      at.push_back(seg.start);
    }
    const std::size_t n = path.size();
    std::vector<bool> keep(n, false);
    keep.front() = keep.back() = true;
    if (n > 1) keep_between(path, vel, at, 0, n - 1, tolerance, keep);
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      times.push_back(rounded(at[i], 1e-4));
      for (double x : path[i]) q.push_back(rounded(rad_to_deg(x), 1e-3));
      for (double x : vel[i]) qd.push_back(rounded(rad_to_deg(x), 1e-2));
    }
    json out = {{"kind", execute::to_string(seg.kind)},
                {"object", seg.object},
                {"gripper", seg.gripper_closed ? "closed" : "open"},
                {"start_s", rounded(seg.start, 1e-6)},
                {"duration_s", rounded(seg.duration, 1e-6)},
                {"blend_m", rounded(seg.blend, 1e-4)},
                {"t", std::move(times)},
                {"q_deg", std::move(q)},
                {"qd_deg_s", std::move(qd)}};
    // The jaws' opening only where it changes (the first segment, and each gripper action that
    // moves them): the page carries it forward, and a 1,000-brick plan, whose jaws never move,
    // stays within its size.
    const double jaw = rounded(seg.jaw_opening, 1e-5);
    if (segments.empty() || jaw != last_jaw) out["jaw_opening_m"] = jaw;
    last_jaw = jaw;
    segments.push_back(std::move(out));
  }
  return {{"form", "segments"},
          {"time_law", "hermite_in_time"},
          {"duration_s", rounded(t.duration(), 1e-6)},
          {"speed", t.speed},
          {"checked_samples", t.checked_samples},
          {"segments", std::move(segments)}};
}

// The page's trajectory JSON, made once per plan (the page asks for the plan after every turn).
// The few most recent plans are kept (sessions, undo steps).
std::shared_ptr<const json> trajectory_json(const execute::Trajectory& t) {
  constexpr std::size_t kKeep = 16;
  static std::mutex mutex;
  static std::deque<std::pair<std::uint64_t, std::shared_ptr<const json>>> cache;
  const std::uint64_t key = fingerprint(t);
  {
    std::lock_guard lock(mutex);
    for (const auto& [k, j] : cache) {
      if (k == key) return j;
    }
  }
  auto made = std::make_shared<const json>(compact_trajectory_json(t));
  std::lock_guard lock(mutex);
  cache.emplace_front(key, made);
  if (cache.size() > kKeep) cache.pop_back();
  return made;
}

}  // namespace

json plan_view(const session::Session& session) {
  session::Turn none;
  json j = session::turn_to_json(none, session.plan(), session.scene());
  json out = {{"robot", std::move(j["robot"])},
              {"placements", std::move(j["placements"])},
              {"motions", std::move(j["motions"])}};
  // The timed, collision-checked motion (mortar::execute); the page plays it when present.
  const execute::Trajectory& trajectory = session.plan().trajectory;
  if (!trajectory.empty()) {
    out["cycle_times"] = std::move(j["cycle_times"]);
    out["trajectory"] = *trajectory_json(trajectory);
  }
  return out;
}

json robot_view(const scene::Scene& scene) {
  json j = execute::make_geometry(scene).to_json();
  j["base"] = pose_to_json(scene.robot().X_WB);
  // What the page needs to time and show the arm: nothing about a robot is written in web/src.
  const robot::RobotModel& model = scene.robot_model();
  const auto deg = [](double rad) { return std::round(rad_to_deg(rad) * 1e9) / 1e9; };
  json home = json::array(), axes = json::array();
  for (int i = 0; i < robot::kAxes; ++i) {
    const robot::AxisLimit& lim = model.limits()[static_cast<std::size_t>(i)];
    home.push_back(deg(model.home()[static_cast<std::size_t>(i)]));
    axes.push_back({{"name", model.description().joints[static_cast<std::size_t>(i)].name},
                    {"min_deg", deg(lim.min)},
                    {"max_deg", deg(lim.max)},
                    {"max_speed_deg_s", deg(lim.max_speed)}});
  }
  j["title"] = model.description().title;
  j["home_deg"] = std::move(home);
  j["axes"] = std::move(axes);
  j["speed"] = execute::Settings{}.speed;  // the keyframe preview's pace (a plan's own timing is its trajectory's)
  return j;
}

json meshes_view(const scene::Scene& scene) {
  json out = json::object();
  for (const scene::Object& o : scene.objects()) {
    if (!o.mesh) continue;
    json vertices = json::array(), triangles = json::array();
    for (const Vec3& v : o.mesh->vertices) {
      for (int k = 0; k < 3; ++k) vertices.push_back(rounded(v[k], 1e-6));
    }
    for (const auto& t : o.mesh->triangles) {
      for (int k : t) triangles.push_back(k);
    }
    out[o.name] = {{"vertices", std::move(vertices)}, {"triangles", std::move(triangles)}};
  }
  return out;
}

json session_view(const session::Session& session) {
  json turns = json::array();
  for (const auto& t : session.turns()) turns.push_back(turn_view(t, session.scene()));
  return {{"scene", scene::scene_to_json(session.scene())},

          {"turns", std::move(turns)},
          {"plan", plan_view(session)},
          {"approved", session.approved()},
          {"undo_depth", session.undo_depth()}};
}

}  // namespace mortar::studio
