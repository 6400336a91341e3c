// Universal Robots URScript: one program (<name>.script): set_tcp, set_payload, movej on joint
// values for the joint-space moves (home and the transfers), movel with poses (rotation
// vectors) in the controller's Base frame for the straight lines, set_digital_out and sleep for
// the gripper; metres and radians. And URScript's own preflight rules.
#include <algorithm>

#include "mortar/export/urscript.hpp"
#include "text.hpp"
#include "writers.hpp"

namespace mortar::robot_program::internal {

namespace {

constexpr int kUrMDecimals = 7;   // [m]: 0.1 µm
constexpr int kUrRadDecimals = 8; // [rad]: 6e-7°
// Tool acceleration of movel at 100 % [m/s²] (URScript's default is 1.2).
constexpr double kTcpAcceleration = 1.2;
constexpr int kUrOutputs = 8;     // controller digital outputs 0…7

std::string joints_text(const robot::Joints& q) {
  std::string s = "[";
  for (int i = 0; i < robot::kAxes; ++i) s += (i ? ", " : "") + fixed(q[static_cast<std::size_t>(i)], kUrRadDecimals);
  return s + "]";
}

std::string pose_text(const Pose& X, Vec3& hint) {
  hint = rotation_vector(X.linear(), hint);
  const Vec3& p = X.translation();
  return "p[" + fixed(p.x(), kUrMDecimals) + ", " + fixed(p.y(), kUrMDecimals) + ", " + fixed(p.z(), kUrMDecimals) +
         ", " + fixed(hint.x(), kUrRadDecimals) + ", " + fixed(hint.y(), kUrRadDecimals) + ", " +
         fixed(hint.z(), kUrRadDecimals) + "]";
}

std::string point_words(const ProgramPoint& p) {
  const std::string& o = p.object;
  if (p.step == "approach") return p.kind == MoveKind::kLin ? "approach: straight line clearing the way" : "approach: above " + o;
  if (p.step == "descend") return "descend to " + o + "'s grasp";
  if (p.step == "grasp") return "grasp " + o;
  if (p.step == "lift") return "lift " + o;
  if (p.step == "transfer") return p.kind == MoveKind::kLin ? "transfer: raise " + o + " higher first" : "transfer " + o;
  if (p.step == "place") return "place " + o + ": straight down onto its place";
  if (p.step == "release") return "release " + o;
  if (p.step == "retreat") return "retreat: straight up from " + o;
  if (p.step == "home") return "rise before going home";
  return p.step;
}

std::vector<File> write_urscript(const WriteContext& ctx) {
  const ExportInput& in = *ctx.in;
  const robot::RobotModel& model = *in.model;
  const Settings& st = ctx.settings;
  const double f = st.speed_percent / 100.0;
  double v_joint = INFINITY, a_joint = INFINITY;
  for (const robot::AxisLimit& lim : model.limits()) {
    v_joint = std::min(v_joint, lim.max_speed);
    a_joint = std::min(a_joint, lim.max_acceleration);
  }
  const std::string joint_speed = "a=" + fixed(f * a_joint, 4) + ", v=" + fixed(f * v_joint, 4);
  const std::string line_speed = "a=" + fixed(f * kTcpAcceleration, 4) + ", v=" + fixed(cp_speed(st, model), 4);
  // The speeds of a move through a reduced-speed zone of TCP speed `cap` (0: none): movel's v is the
  // cap; movej's v (every joint's) keeps Σ v·lever under it.
  std::array<double, robot::kAxes> all_at{};
  all_at.fill(f * v_joint);
  const auto joint_speed_for = [&](double cap) {
    if (cap <= 0.0) return joint_speed;
    return "a=" + fixed(f * a_joint, 4) + ", v=" + fixed(f * v_joint * joint_fraction_for(in, all_at, cap), 4);
  };
  const auto line_speed_for = [&](double cap) {
    if (cap <= 0.0) return line_speed;
    return "a=" + fixed(f * kTcpAcceleration, 4) + ", v=" + fixed(std::min(cap, cp_speed(st, model)), 4);
  };
  // TCP poses in the controller's Base frame: X_SW = (X_WB · X_B_solver)⁻¹.
  const Pose X_SW = (in.robot.X_WB * model.description().X_B_solver).inverse(Eigen::Isometry);
  const ProgramPoints program = program_points(in);

  std::string t;
  const auto add = [&t](const std::string& line) { t += line + "\n"; };
  add("def " + ctx.name + "():");
  for (const std::string& line : header_lines(ctx, model.description().title)) add("  # " + line);
  add("  # Units: metres and radians. movel poses p[x, y, z, rx, ry, rz] are TCP poses (rotation vectors)");
  add("  # in the controller's Base frame; movej takes joint values. A move without r= ends at rest before");
  add("  # the next line runs. Gripper: digital output " + std::to_string(st.gripper_output) + " True closes it, False opens it.");
  if (program.follows_trajectory) {
    add("  # Motion: the plan's timed, collision-checked trajectory, segment by segment. r= is the radius of");
    add("  # the blend whose swept path was collision-checked; points where the gripper acts and where the");
    add("  # object is set down stop. Moves through a reduced-speed zone carry that zone's TCP speed (movel's");
    add("  # v; movej's v low enough that no joint motion moves the TCP faster).");
  } else {
    add("  # Motion: the plan's keyframes (the plan has no timed trajectory).");
  }
  for (const auto& w : ctx.warnings) add("  # Note: " + ascii(w));
  Vec3 hint = Vec3::Zero();
  add("  set_tcp(" + pose_text(in.robot.X_FT, hint) + ")");
  add("  set_payload(" + fixed(st.tool_mass, 3) + ", [0.0, 0.0, " + fixed(in.robot.X_FT.translation().z() / 2, 4) + "])");
  add("  movej(" + joints_text(model.home()) + ", " + joint_speed + ")  # home");
  const std::string out = "  set_digital_out(" + std::to_string(st.gripper_output) + ", ";
  const std::string wait = "  sleep(" + fixed(st.gripper_wait, 2) + ")";
  add(out + "False)  # gripper open");
  add(wait);
  hint = Vec3::Zero();
  const std::size_t placements = in.plan->layout.placements.size();
  for (std::size_t j = 0; j < program.points.size(); ++j) {
    const ProgramPoint& p = program.points[j];
    if (p.home) continue;
    if (p.placement >= 0 && (j == 0 || program.points[j - 1].placement != p.placement)) {
      add("  # placement " + std::to_string(p.placement + 1) + " of " + std::to_string(placements) + ": " + ascii(p.object));
    }
    const std::string blend = p.blended && program.follows_trajectory ? ", r=" + fixed(p.blend, 4) : "";
    const std::string zone = p.max_tcp_speed > 0.0 ? " (in the zone " + ascii(p.zone) + ")" : "";
    if (p.kind == MoveKind::kPtp) {
      add("  movej(" + joints_text(p.joints) + ", " + joint_speed_for(p.max_tcp_speed) + blend + ")  # " + p.name + ": " +
          ascii(point_words(p)) + zone);
    } else {
      add("  movel(" + pose_text(X_SW * p.X_W_tcp, hint) + ", " + line_speed_for(p.max_tcp_speed) + blend + ")  # " + p.name +
          ": " + ascii(point_words(p)) + zone + "; joints " + joints_text(p.joints));
    }
    if (p.gripper_after) {
      add(out + (p.gripper_closed ? "True)  # " : "False)  # ") + gripper_words(p));
      add(wait);
    }
  }
  add("  movej(" + joints_text(model.home()) + ", " +
      joint_speed_for(!program.points.empty() && program.points.back().home ? program.points.back().max_tcp_speed : 0.0) +
      ")  # home");
  add("end");
  add(ctx.name + "()");
  return {{ctx.name + ".script", t}};
}

class UrscriptWriter final : public Writer {
 public:
  Format format() const override { return Format::kUrscript; }
  std::string_view language() const override { return "urscript"; }

  void check(const WriteContext& ctx, Findings& f) const override {
    const Settings& st = ctx.settings;
    if (const auto why = identifier_problem(ctx.name, 0, "URScript"); !why.empty()) {
      f.error("URScript cannot use the program name '" + ascii(ctx.name) + "': " + why + ".", "settings.program_name");
    }
    if (st.gripper_output < 0 || st.gripper_output >= kUrOutputs) {
      f.error("The gripper output " + std::to_string(st.gripper_output) +
              " does not exist on a Universal Robots controller: set_digital_out takes 0 to 7.", "settings.gripper_output");
    }
    const double payload = ctx.in->model->description().payload;
    if (!(st.tool_mass > 0.0 && st.tool_mass < payload)) {
      f.error("The tool mass " + fixed(st.tool_mass, 3) + " kg is out of range: more than 0 and less than the arm's " +
              fixed(payload, 1) + " kg payload.", "settings.tool_mass");
    }
    check_lines(ctx, LineRules{"movel", "movel's v", {}, {}}, f);
  }

  std::vector<File> write(const WriteContext& ctx) const override { return write_urscript(ctx); }
};

}  // namespace

const Writer& urscript_writer() {
  static const UrscriptWriter writer;
  return writer;
}

}  // namespace mortar::robot_program::internal
