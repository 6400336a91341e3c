// ABB RAPID: one module (<name>.mod) with the tool, the work object, the speed and zone data,
// the home jointtarget and one robtarget per point (quaternion real part first, confdata from
// the point's joints); MoveAbsJ home, MoveJ / MoveL, the gripper by SetDO after WaitTime \InPos.
// And RAPID's own preflight rules (cfx along MoveL, names).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mortar/export/rapid.hpp"
#include "mortar/plan/motion.hpp"
#include "text.hpp"
#include "writers.hpp"

namespace mortar::robot_program::internal {

namespace {

constexpr int kQuatDecimals = 9;
// RAPID identifiers hold at most this many characters.
constexpr std::size_t kRapidNameLimit = 32;
// Speed data beside the TCP speed: reorientation [deg/s] at 100 %, external axes (unused).
constexpr double kMaxOriSpeedDeg = 500.0;

std::string pose_text(const Pose& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 p = X.translation() * 1000.0;
  return "[[" + fixed(p.x(), kMmDecimals) + "," + fixed(p.y(), kMmDecimals) + "," + fixed(p.z(), kMmDecimals) + "],[" +
         fixed(q.w(), kQuatDecimals) + "," + fixed(q.x(), kQuatDecimals) + "," + fixed(q.y(), kQuatDecimals) + "," +
         fixed(q.z(), kQuatDecimals) + "]]";
}

std::string joints_text(const robot::Joints& q) {
  std::string s = "[";
  for (int i = 0; i < robot::kAxes; ++i) s += (i ? "," : "") + fixed(rad_to_deg(q[static_cast<std::size_t>(i)]), kDegDecimals);
  return s + "]";
}

constexpr const char* kNoExternalAxes = "[9E+09,9E+09,9E+09,9E+09,9E+09,9E+09]";

std::string target_name(const ProgramPoint& p) { return "p" + p.name.substr(2); }  // XP12 → p12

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

std::string conf_words(int cfx) {
  return "cfx " + std::to_string(cfx) + " (wrist centre " + ((cfx & 4) ? "behind" : "in front of") + " axis 1, " +
         ((cfx & 2) ? "behind" : "in front of") + " the lower arm, axis 5 " + ((cfx & 1) ? "negative" : "positive") + ")";
}

std::vector<File> write_rapid(const WriteContext& ctx) {
  const ExportInput& in = *ctx.in;
  const robot::RobotModel& model = *in.model;
  const Settings& st = ctx.settings;
  const ProgramPoints program = program_points(in);
  std::string t;
  const auto add = [&t](const std::string& line) { t += line + "\n"; };
  add("MODULE " + ctx.name);
  for (const std::string& line : header_lines(ctx, model.description().title)) add("  ! " + line);
  add("  ! Units: mm, degrees; orientations as quaternions [q1,q2,q3,q4] = [w,x,y,z]. Robtargets are TCP");
  add("  ! poses in wobjMortar, the scene's world frame seen from the robot base (this assumes the");
  add("  ! controller's world frame is the robot base). Gripper: " + st.gripper_signal + " 1 closes it, 0 opens it.");
  if (program.follows_trajectory) {
    add("  ! Motion: the plan's timed, collision-checked trajectory, segment by segment: MoveJ to the end of");
    add("  ! each joint-space move, MoveL along each straight line. A point the trajectory passes without");
    add("  ! stopping has the zonedata of the blend radius that was collision-checked there (zMortar<mm>);");
    add("  ! where the gripper acts and the object is set down it is a stop point (fine). Moves through a");
    add("  ! reduced-speed zone have that zone's TCP speed (vMortarZone<mm/s>).");
  } else {
    add("  ! Motion: the plan's keyframes (no timed trajectory); zMortar on passing points.");
  }
  for (const auto& w : ctx.warnings) add("  ! Note: " + ascii(w));
  const double tool_len = in.robot.X_FT.translation().norm();
  add("  PERS tooldata tMortar:=[TRUE," + pose_text(in.robot.X_FT) + ",[" + fixed(st.tool_mass, 3) + ",[0,0," +
      fixed(tool_len * 500.0, 1) + "],[1,0,0,0],0,0,0]];");
  add("  PERS wobjdata wobjMortar:=[FALSE,TRUE,\"\"," + pose_text(in.robot.X_WB.inverse(Eigen::Isometry)) +
      ",[[0,0,0],[1,0,0,0]]];");
  add("  CONST speeddata vMortar:=[" + fixed(cp_speed(st, model) * 1000.0, 1) + "," +
      fixed(kMaxOriSpeedDeg * st.speed_percent / 100.0, 1) + ",5000,1000]; ! [mm/s] " + fixed(st.speed_percent, 1) +
      "% of " + fixed(model.description().max_tcp_speed, 1) + " m/s");
  // Zone data of a radius r [m], in the proportions of ABB's predefined zN.
  const auto zone_text = [](double r) {
    return "[FALSE," + fixed(r * 1000.0, 1) + "," + fixed(r * 1500.0, 1) + "," + fixed(r * 1500.0, 1) + "," +
           fixed(r * 150.0, 2) + "," + fixed(r * 1500.0, 1) + "," + fixed(r * 150.0, 2) + "]";
  };
  std::vector<double> radii, caps;
  for (const ProgramPoint& p : program.points) {
    if (p.blended && p.blend > 0.0 && std::find(radii.begin(), radii.end(), p.blend) == radii.end()) radii.push_back(p.blend);
    if (p.max_tcp_speed > 0.0 && std::find(caps.begin(), caps.end(), p.max_tcp_speed) == caps.end()) caps.push_back(p.max_tcp_speed);
  }
  std::sort(radii.begin(), radii.end());
  std::sort(caps.begin(), caps.end());
  const auto zone_name = [](double r) { return "zMortar" + std::to_string(static_cast<long>(std::lround(r * 1000.0))); };
  const auto speed_name = [](double v) { return "vMortarZone" + std::to_string(static_cast<long>(std::lround(v * 1000.0))); };
  if (program.follows_trajectory) {
    for (double r : radii) add("  CONST zonedata " + zone_name(r) + ":=" + zone_text(r) + "; ! a checked blend of " + fixed(r * 1000.0, 0) + " mm");
  } else {
    add("  CONST zonedata zMortar:=" + zone_text(st.blend_distance) + "; ! passing points");
  }
  for (double v : caps) {
    add("  CONST speeddata " + speed_name(v) + ":=[" + fixed(std::min(v, cp_speed(st, model)) * 1000.0, 1) + "," +
        fixed(kMaxOriSpeedDeg * st.speed_percent / 100.0, 1) + ",5000,1000]; ! [mm/s] a reduced-speed zone's TCP speed");
  }
  add("  CONST jointtarget jMortarHome:=[" + joints_text(model.home()) + "," + kNoExternalAxes + "];");
  for (const ProgramPoint& p : program.points) {
    if (p.home) continue;
    const RapidConf c = rapid_conf(model, p.joints);
    add("  CONST robtarget " + target_name(p) + ":=[" + pose_text(p.X_W_tcp) + ",[" + std::to_string(c.cf1) + "," +
        std::to_string(c.cf4) + "," + std::to_string(c.cf6) + "," + std::to_string(c.cfx) + "]," + kNoExternalAxes +
        "]; ! " + ascii(p.object) + " " + p.step + ", joints " + joints_text(p.joints));
  }
  add("");
  add("  PROC main()");
  add("    ConfJ \\On;");
  add("    ConfL \\On;");
  add("    MoveAbsJ jMortarHome, vMortar, fine, tMortar; ! home");
  const std::string gripper_wait = "    WaitTime " + fixed(st.gripper_wait, 2) + ";";
  add("    WaitTime \\InPos, 0; ! stand still before the output switches");
  add("    SetDO " + st.gripper_signal + ", 0; ! gripper open");
  add(gripper_wait);
  const std::size_t placements = in.plan->layout.placements.size();
  for (std::size_t j = 0; j < program.points.size(); ++j) {
    const ProgramPoint& p = program.points[j];
    if (p.home) continue;
    if (p.placement >= 0 && (j == 0 || program.points[j - 1].placement != p.placement)) {
      add("    ! placement " + std::to_string(p.placement + 1) + " of " + std::to_string(placements) + ": " +
          ascii(p.object));
    }
    const std::string kind = p.kind == MoveKind::kPtp ? "MoveJ" : "MoveL";
    const std::string zone = !p.blended ? "fine" : program.follows_trajectory ? zone_name(p.blend) : "zMortar";
    const std::string speed = p.max_tcp_speed > 0.0 ? speed_name(p.max_tcp_speed) : "vMortar";
    add("    " + kind + " " + target_name(p) + ", " + speed + ", " + zone + ", tMortar \\WObj:=wobjMortar; ! " +
        ascii(point_words(p)) + (p.max_tcp_speed > 0.0 ? " (in the zone " + ascii(p.zone) + ")" : ""));
    if (p.gripper_after) {
      add("    WaitTime \\InPos, 0; ! the gripper acts only once the robot stands here");
      add("    SetDO " + st.gripper_signal + (p.gripper_closed ? ", 1; ! " : ", 0; ! ") + gripper_words(p));
      add(gripper_wait);
    }
  }
  const bool home_slowed = !program.points.empty() && program.points.back().home && program.points.back().max_tcp_speed > 0.0;
  add("    MoveAbsJ jMortarHome, " + (home_slowed ? speed_name(program.points.back().max_tcp_speed) : std::string("vMortar")) +
      ", fine, tMortar; ! home");
  add("  ENDPROC");
  add("ENDMODULE");
  return {{ctx.name + ".mod", t}};
}

class RapidWriter final : public Writer {
 public:
  Format format() const override { return Format::kRapid; }
  std::string_view language() const override { return "rapid"; }

  void check(const WriteContext& ctx, Findings& f) const override {
    const Settings& st = ctx.settings;
    if (const auto why = identifier_problem(ctx.name, kRapidNameLimit, "RAPID"); !why.empty()) {
      f.error("RAPID cannot use the module name '" + ascii(ctx.name) + "': " + why + ".", "settings.program_name");
    }
    if (const auto why = identifier_problem(st.gripper_signal, kRapidNameLimit, "RAPID"); !why.empty()) {
      f.error("RAPID cannot use the gripper signal '" + ascii(st.gripper_signal) + "': " + why + ".", "settings.gripper_signal");
    }
    if (!(st.tool_mass > 0.0 && st.tool_mass <= 500.0)) {
      f.error("The tool mass " + fixed(st.tool_mass, 3) + " kg is out of range: RAPID's tooldata needs 0 < mass ≤ 500 kg.",
              "settings.tool_mass");
    }
    const robot::RobotModel& model = *ctx.in->model;
    LineRules rules{"MoveL", "the speeddata's v_tcp",
                    [&model](const robot::Joints& q) { return rapid_conf(model, q).cfx; }, conf_words};
    check_lines(ctx, rules, f);
  }

  std::vector<File> write(const WriteContext& ctx) const override { return write_rapid(ctx); }
};

}  // namespace

const Writer& rapid_writer() {
  static const RapidWriter writer;
  return writer;
}

}  // namespace mortar::robot_program::internal
