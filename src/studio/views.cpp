#include "mortar/studio/views.hpp"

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

// [deg] how far the page's straight line (in s) between kept waypoints may pass from a dropped one.
constexpr double kThinTolerance = 0.02;

// Which waypoints of a segment's path to keep: both ends, and in between only those the straight
// line between their kept neighbours misses by more than kThinTolerance (Douglas–Peucker, in the
// path parameter s and each joint). A joint-space move keeps its two ends; a straight Cartesian
// line a handful.
void keep_between(const std::vector<robot::Joints>& path, std::size_t a, std::size_t b, std::vector<bool>& keep) {
  if (b <= a + 1) return;
  double worst = 0;
  std::size_t at = a;
  for (std::size_t i = a + 1; i < b; ++i) {
    const double u = static_cast<double>(i - a) / static_cast<double>(b - a);
    for (std::size_t j = 0; j < path[i].size(); ++j) {
      const double line = path[a][j] + (path[b][j] - path[a][j]) * u;
      const double off = std::abs(rad_to_deg(path[i][j] - line));
      if (off > worst) { worst = off; at = i; }
    }
  }
  if (worst <= kThinTolerance) return;
  keep[at] = true;
  keep_between(path, a, at, keep);
  keep_between(path, at, b, keep);
}

// The trajectory as the page plays it, compactly: each segment with its time law and its thinned
// joint waypoints, instead of samples every 20 ms (a 1,000-brick plan: ~3 MB instead of ~90 MB).
// The page computes s = 10τ³ − 15τ⁴ + 6τ⁵ of τ = (t − start)/duration and interpolates the joints
// linearly in s between the waypoints; a segment's end is its last waypoint exactly.
json compact_trajectory_json(const execute::Trajectory& t) {
  json segments = json::array();
  for (const execute::Segment& seg : t.segments) {
    json s = json::array(), q = json::array();
    const std::size_t n = seg.path.size();
    std::vector<bool> keep(n, false);
    if (n > 0) keep.front() = keep.back() = true;
    if (n > 1) keep_between(seg.path, 0, n - 1, keep);
    for (std::size_t i = 0; i < n; ++i) {
      if (!keep[i]) continue;
      if (n > 1) s.push_back(rounded(static_cast<double>(i) / static_cast<double>(n - 1), 1e-6));
      for (double x : seg.path[i]) q.push_back(rounded(rad_to_deg(x), 1e-3));
    }
    segments.push_back({{"kind", execute::to_string(seg.kind)},
                        {"object", seg.object},
                        {"gripper", seg.gripper_closed ? "closed" : "open"},
                        {"start_s", rounded(seg.start, 1e-6)},
                        {"duration_s", rounded(seg.duration, 1e-6)},
                        {"s", std::move(s)},
                        {"q_deg", std::move(q)}});
  }
  return {{"form", "segments"},
          {"time_law", "quintic"},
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
  j["speed"] = execute::Settings{}.speed;
  return j;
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
