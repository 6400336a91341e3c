#include "mortar/session/plan_json.hpp"

#include <cmath>
#include <cstdio>

namespace mortar::session {

using nlohmann::json;

namespace {

double tidy_deg(double rad) {
  const double d = std::round(rad_to_deg(rad) * 1e9) / 1e9;
  return d == 0.0 ? 0.0 : d;
}

}  // namespace

json turn_to_json(const Turn& turn, const Plan& plan, const scene::Scene& scene, const JsonOptions& options) {
  json placements = json::array();
  for (const auto& p : plan.layout.placements) {
    placements.push_back({{"object", p.object}, {"from", pose_to_json(p.X_W_from)}, {"to", pose_to_json(p.X_W_to)}});
  }
  json motions = json::array();
  for (const auto& m : plan.motions) {
    json q = json::array();
    for (double a : m.joints) q.push_back(tidy_deg(a));
    motions.push_back({{"object", m.object}, {"step", plan::to_string(m.step)},
                       {"gripper", m.gripper_closed ? "closed" : "open"},
                       {"tcp", pose_to_json(m.X_W_tcp)}, {"joints_deg", std::move(q)}});
  }
  json out = {{"turn", turn.number},
              {"said", turn.said},
              {"status", to_string(turn.status)},
              {"message", turn.message},
              {"backend", turn.backend},
              {"primitives", turn.primitives},
              {"robot", {{"model", scene.robot().model},
                         {"base", pose_to_json(scene.robot().X_WB)},
                         {"tool", pose_to_json(scene.robot().X_FT)}}},
              {"placements", std::move(placements)},
              {"motions", std::move(motions)}};
  if (!turn.choices.empty()) out["choices"] = turn.choices;
  if (turn.answer) out["answer"] = true;
  if (!turn.subject.empty()) out["subject"] = turn.subject;
  if (!plan.trajectory.empty()) {
    out["cycle_times"] = execute::cycle_times_to_json(plan.trajectory);
    if (options.trajectory) out["trajectory"] = execute::trajectory_to_json(plan.trajectory, options.sample_period);
  }
  return out;
}

std::string turn_summary(const Turn& turn, const Plan& plan, bool verbose) {
  std::string out;
  char buf[256];
  const char* mark = turn.status == Status::kOk ? "ok" : turn.status == Status::kNeedsClarification ? "question" : turn.status == Status::kInfeasible ? "cannot do" : "not a task";
  std::snprintf(buf, sizeof buf, "[%s] ", mark);
  out += buf + turn.message + "\n";
  if (!turn.choices.empty()) {
    out += "  choices:";
    for (const auto& c : turn.choices) out += " [" + c + "]";
    out += "\n";
  }
  if (turn.status != Status::kOk || !verbose) return out;
  int i = 0;
  for (const auto& p : plan.layout.placements) {
    const Vec3 a = p.X_W_from.translation(), b = p.X_W_to.translation();
    std::snprintf(buf, sizeof buf, "  %2d. %-12s (%.3f, %.3f, %.3f) -> (%.3f, %.3f, %.3f) m, yaw %.0f°\n", ++i,
                  p.object.c_str(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), rad_to_deg(yaw_of(p.X_W_to.linear())));
    out += buf;
  }
  if (!plan.trajectory.empty()) {
    std::snprintf(buf, sizeof buf, "  cycle time %.1f s in all at %.0f%% of the axis speeds:", plan.trajectory.duration(),
                  plan.trajectory.speed * 100);
    out += buf;
    for (const auto& c : plan.trajectory.cycles) {
      std::snprintf(buf, sizeof buf, " %s %.1f s%s", c.object.c_str(), c.duration,
                    &c == &plan.trajectory.cycles.back() ? "" : ",");
      out += buf;
    }
    out += "\n";
  }
  return out;
}

}  // namespace mortar::session
