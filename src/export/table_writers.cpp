// JSON (everything a cell needs, with provenance) and CSV (one joint waypoint per row) exports.
// Units as in every mortar file a person reads: metres and degrees (seconds for times).
#include <cmath>
#include <nlohmann/json.hpp>

#include "mortar/execute/trajectory.hpp"
#include "mortar/export/krl.hpp"
#include "mortar/plan/motion.hpp"
#include "text.hpp"
#include "writers.hpp"

namespace mortar::robot_program::internal {

namespace {

using ojson = nlohmann::ordered_json;

// Numbers rounded to the decimals the files promise, so the output is stable text.
double round_to(double v, int decimals) {
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(v * scale) / scale;
  return r == 0.0 ? 0.0 : r;
}

ojson pose_json(const Pose& X) {
  const Vec3 rpy = matrix_to_rpy(X.linear());
  ojson xyz = ojson::array(), r = ojson::array();
  for (int i = 0; i < 3; ++i) xyz.push_back(round_to(X.translation()[i], kMDecimals));
  for (int i = 0; i < 3; ++i) r.push_back(round_to(rad_to_deg(rpy[i]), kDegDecimals));
  return {{"xyz", xyz}, {"rpy_deg", r}};
}

ojson joints_json(const robot::Joints& q) {
  ojson a = ojson::array();
  for (double v : q) a.push_back(round_to(rad_to_deg(v), kDegDecimals));
  return a;
}

}  // namespace

std::vector<File> write_json(const WriteContext& ctx) {
  const ExportInput& in = *ctx.in;
  const session::Plan& plan = *in.plan;
  const scene::RobotSetup& robot = in.robot;
  const robot::RobotModel& model = *in.model;
  const bool kuka = model.description().language == "krl";
  ojson conversation = ojson::array();
  for (const auto& t : in.conversation) {
    conversation.push_back({{"turn", t.number}, {"said", t.said}, {"status", t.status}});
  }
  // Each keyframe with the program point that stands at it (KRL name, how it is reached).
  const ProgramPoints program = program_points(in);
  std::vector<const ProgramPoint*> at(plan.motions.size(), nullptr);
  for (const ProgramPoint& p : program.points) {
    if (p.keyframe >= 0) at[static_cast<std::size_t>(p.keyframe)] = &p;
  }
  ojson keyframes = ojson::array();
  for (std::size_t i = 0; i < plan.motions.size(); ++i) {
    const plan::Motion& m = plan.motions[i];
    const ProgramPoint* p = at[i];
    ojson k = {{"index", i + 1},
               {"object", m.object},
               {"step", plan::to_string(m.step)},
               {"gripper", m.gripper_closed ? "closed" : "open"},
               {"point", p ? ojson(p->name) : ojson(nullptr)},
               {"move", p ? ojson(p->kind == MoveKind::kPtp ? "ptp" : "lin") : ojson(nullptr)},
               {"blend", p && p->blended},
               {"tcp", pose_json(m.X_W_tcp)},
               {"joints_deg", joints_json(m.joints)}};
    if (kuka) {  // the KRL configuration of the point, for cells that drive a KUKA from this file
      k["kuka_status"] = status_bits(model, m.joints);
      k["kuka_turn"] = turn_bits(m.joints);
    }
    keyframes.push_back(std::move(k));
  }
  ojson out = {
      {"format", "mortar.robot_program"},
      {"version", 1},
      {"program", ctx.name},
      {"checksum", ctx.checksum},
      {"scene", {{"name", in.scene_name}, {"file", ctx.provenance.scene_file}}},
      {"session_file", ctx.provenance.session_file},
      {"conversation", conversation},
      {"robot", {{"model", robot.model}, {"base", pose_json(robot.X_WB)}, {"tool", pose_json(robot.X_FT)}}},
      {"units", {{"length", "m"}, {"angle", "deg"}, {"time", "s"}}},
      {"settings",
       {{"speed_percent", ctx.settings.speed_percent},
        {"cp_speed_m_s", round_to(cp_speed(ctx.settings, model), 6)},
        {"gripper_output", ctx.settings.gripper_output},
        {"gripper_wait_s", ctx.settings.gripper_wait},
        {"blend_distance_m", ctx.settings.blend_distance}}},
      {"home_deg", joints_json(model.home())},
      {"keyframes", keyframes},
      // The timed, collision-checked trajectory (mortar::execute) when the plan has one; else
      // null, and the keyframes above are the whole motion.
      {"trajectory", plan.trajectory.empty()
                         ? ojson(nullptr)
                         : ojson::parse(execute::trajectory_to_json(plan.trajectory, ctx.settings.sample_period).dump())},
      {"notes", ctx.warnings},
  };
  return {{ctx.name + ".json", out.dump(2) + "\n"}};
}

std::vector<File> write_csv(const WriteContext& ctx) {
  const session::Plan& plan = *ctx.in->plan;
  std::string text =
      "index,object,step,gripper,move,a1_deg,a2_deg,a3_deg,a4_deg,a5_deg,a6_deg,x_m,y_m,z_m,roll_deg,pitch_deg,"
      "yaw_deg\n";
  const robot::Arm arm = ctx.in->arm();
  auto row = [&](std::size_t index, const std::string& object, const std::string& step, const std::string& gripper,
                 const std::string& move, const robot::Joints& q, const Pose& X) {
    text += std::to_string(index) + "," + object + "," + step + "," + gripper + "," + move;
    for (double v : q) text += "," + fixed(rad_to_deg(v), kDegDecimals);
    for (int i = 0; i < 3; ++i) text += "," + fixed(X.translation()[i], kMDecimals);
    const Vec3 rpy = matrix_to_rpy(X.linear());
    for (int i = 0; i < 3; ++i) text += "," + fixed(rad_to_deg(rpy[i]), kDegDecimals);
    text += "\n";
  };
  const robot::Joints home = arm.model().home();
  row(0, "", "home", "open", "ptp", home, arm.tcp_pose(home));
  // The program's points (the trajectory's segment ends when the plan has one), home last.
  const ProgramPoints program = program_points(*ctx.in);
  std::size_t index = 0;
  for (const ProgramPoint& p : program.points) {
    if (p.home) continue;
    // Object names are scene names (no commas); quote them anyway if one ever holds one.
    std::string object = p.object;
    if (object.find_first_of(",\"") != std::string::npos) {
      std::string q = "\"";
      for (char c : object) q += c == '"' ? std::string("\"\"") : std::string(1, c);
      object = q + "\"";
    }
    row(++index, object, p.step, p.gripper_closed ? "closed" : "open", p.kind == MoveKind::kPtp ? "ptp" : "lin",
        p.joints, p.X_W_tcp);
  }
  row(index + 1, "", "home", "open", "ptp", home, arm.tcp_pose(home));
  std::vector<File> files{{ctx.name + ".csv", text}};
  // The timed trajectory, when the plan has one: one joint sample per row.
  if (!plan.trajectory.empty()) {
    std::string traj = "t_s,a1_deg,a2_deg,a3_deg,a4_deg,a5_deg,a6_deg\n";
    for (const auto& smp : plan.trajectory.sample(ctx.settings.sample_period)) {
      traj += fixed(smp.t, 3);
      for (double v : smp.q) traj += "," + fixed(rad_to_deg(v), kDegDecimals);
      traj += "\n";
    }
    files.push_back({ctx.name + "_trajectory.csv", traj});
  }
  return files;
}

namespace {

// JSON and CSV: any robot's plan, no rules of their own beyond the vendor-neutral ones.
class TableWriter final : public Writer {
 public:
  explicit TableWriter(Format f) : format_(f) {}
  Format format() const override { return format_; }
  std::string_view language() const override { return ""; }
  void check(const WriteContext&, Findings&) const override {}
  std::vector<File> write(const WriteContext& ctx) const override {
    return format_ == Format::kJson ? write_json(ctx) : write_csv(ctx);
  }

 private:
  Format format_;
};

}  // namespace

const Writer& json_writer() {
  static const TableWriter writer(Format::kJson);
  return writer;
}

const Writer& csv_writer() {
  static const TableWriter writer(Format::kCsv);
  return writer;
}

}  // namespace mortar::robot_program::internal
