#include "mortar/studio/views.hpp"

#include <cmath>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <utility>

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

// [s] between the trajectory samples the page plays (linear interpolation between them).
constexpr double kSamplePeriod = 0.02;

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

// The page's trajectory JSON (execute::trajectory_to_json), made once per plan: sampling a plan
// of minutes every 20 ms is most of what a plan view costs, and the page asks for the plan after
// every turn. The few most recent plans are kept (sessions, undo steps).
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
  auto made = std::make_shared<const json>(execute::trajectory_to_json(t, kSamplePeriod));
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
