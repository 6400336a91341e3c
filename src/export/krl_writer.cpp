// KUKA KRL: a .src (the motions) and a .dat (the points), CRLF line ends as the controller's
// own files have them; and KRL's own preflight rules (Status along LIN moves, $OUT, names).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "mortar/export/krl.hpp"
#include "mortar/plan/motion.hpp"
#include "text.hpp"
#include "writers.hpp"

namespace mortar::robot_program::internal {

namespace {

constexpr const char* kEol = "\r\n";
// How far a PTP passing point (above the pick) may be rounded off [%] ($APO.CPTP).
constexpr int kPtpBlendPercent = 50;

std::string frame_text(const KrlFrame& f) {
  return "X " + fixed(f.x, kMmDecimals) + ",Y " + fixed(f.y, kMmDecimals) + ",Z " + fixed(f.z, kMmDecimals) +
         ",A " + fixed(f.a, kDegDecimals) + ",B " + fixed(f.b, kDegDecimals) + ",C " + fixed(f.c, kDegDecimals);
}

constexpr const char* kExternalAxes = ",E1 0.0,E2 0.0,E3 0.0,E4 0.0,E5 0.0,E6 0.0";

std::string axis_text(const robot::Joints& q) {
  std::string s;
  for (int i = 0; i < robot::kAxes; ++i) {
    s += (i ? ",A" : "A") + std::to_string(i + 1) + " " + fixed(rad_to_deg(q[static_cast<std::size_t>(i)]), kDegDecimals);
  }
  return s;
}

struct Lines {
  std::string text;
  void add(const std::string& line) { text += line + kEol; }
};

// What the move to a point of the trajectory does, for its comment.
std::string point_words(const ProgramPoint& p) {
  const std::string& o = p.object;
  const bool line = p.kind == MoveKind::kLin;
  if (p.step == "approach") return line ? "approach: straight line clearing the way" : "approach: above " + o + ", gripper open";
  if (p.step == "descend") return "descend to " + o + "'s grasp";
  if (p.step == "grasp") return "grasp " + o;
  if (p.step == "lift") return "lift " + o;
  if (p.step == "transfer") return line ? "transfer: raise " + o + " higher first" : "transfer " + o + " to the via point above its place";
  if (p.step == "place") return "place " + o + ": straight down onto its place";
  if (p.step == "release") return "release " + o;
  if (p.step == "retreat") return "retreat: straight up from " + o;
  if (p.step == "home") return line ? "rise before going home" : "home";
  return p.step;
}

std::string step_words(const plan::Motion& m) {
  switch (m.step) {
    case plan::Step::kApproach: return "approach: above " + m.object + ", gripper open";
    case plan::Step::kDescend: return "descend to " + m.object + "'s grasp";
    case plan::Step::kGrasp: return "grasp " + m.object;
    case plan::Step::kLift: return "lift " + m.object;
    case plan::Step::kTransfer: return "transfer " + m.object + " to its place";
    case plan::Step::kRelease: return "release " + m.object;
  }
  return "";
}

}  // namespace

std::vector<File> write_krl(const WriteContext& ctx) {
  const ExportInput& in = *ctx.in;
  const session::Plan& plan = *in.plan;
  const scene::RobotSetup& robot = in.robot;
  const robot::RobotModel& model = *in.model;
  const Settings& st = ctx.settings;
  const std::string out_n = "$OUT[" + std::to_string(st.gripper_output) + "]";
  const ProgramPoints program = program_points(in);

  // ---- .src
  Lines src;
  src.add("&ACCESS RVP");
  src.add("&REL 1");
  src.add("DEF " + ctx.name + "( )");
  src.add(";FOLD mortar export: what this program is");
  for (const std::string& line : header_lines(ctx, model.description().title)) src.add(";  " + line);
  src.add(";  Units: mm and degrees; A/B/C = Rz(A)*Ry(B)*Rx(C). Points are TCP poses in $BASE, the");
  src.add(";  scene's world frame seen from the robot (this assumes the controller's $WORLD is the robot base).");
  src.add(";  Gripper: " + out_n + " TRUE closes it, FALSE opens it.");
  if (program.follows_trajectory) {
    src.add(";  Motion: the plan's timed, collision-checked trajectory (mortar::execute), segment by segment:");
    src.add(";  PTP to the end of each joint-space move (E6POS with the configuration's S/T), LIN along each");
    src.add(";  straight line, so the controller visits only points the execution layer checked. A point the");
    src.add(";  trajectory passes without stopping is approximated with C_DIS and the $APO.CDIS set just before");
    src.add(";  it: the radius of the blend whose swept path was collision-checked. Points where the gripper");
    src.add(";  acts and where the object is set down are exact stops. Moves through a reduced-speed zone");
    src.add(";  carry the zone's TCP speed ($VEL.CP on LIN, a lower BAS(#VEL_PTP) on PTP).");
  } else {
    src.add(";  Motion: the plan's keyframes (the plan has no timed trajectory); C_PTP/C_DIS on passing points.");
  }
  for (const auto& w : ctx.warnings) src.add(";  Note: " + ascii(w));
  src.add(";ENDFOLD");
  src.add(";FOLD INI");
  src.add("  ;FOLD BASISTECH INI");
  src.add("    GLOBAL INTERRUPT DECL 3 WHEN $STOPMESS==TRUE DO IR_STOPM ( )");
  src.add("    INTERRUPT ON 3");
  src.add("    BAS (#INITMOV,0 )");
  src.add("  ;ENDFOLD (BASISTECH INI)");
  src.add("  ;FOLD USER INI (mortar settings)");
  src.add("    $BASE = XMORTAR_BASE ; the scene's world frame, seen from the robot base");
  src.add("    $TOOL = XMORTAR_TOOL ; the scene's tool centre point on the flange");
  src.add("    $IPO_MODE = #BASE");
  src.add("    $ORI_TYPE = #VAR");
  src.add("    BAS (#VEL_PTP," + fixed(st.speed_percent, 1) + " ) ; [%] of each axis's maximum speed");
  src.add("    $VEL.CP = " + fixed(cp_speed(st, model), 3) + " ; [m/s] " + fixed(st.speed_percent, 1) + "% of " +
          fixed(model.description().max_tcp_speed, 1) + " m/s");
  if (program.follows_trajectory) {
    src.add("    $APO.CDIS = 0.0 ; [mm] set before each blended point to its checked blend radius");
  } else {
    src.add("    $APO.CDIS = " + fixed(st.blend_distance * 1000.0, 1) + " ; [mm] blending of LIN passing points (C_DIS)");
    src.add("    $APO.CPTP = " + std::to_string(kPtpBlendPercent) + " ; [%] blending of PTP passing points (C_PTP)");
  }
  src.add("  ;ENDFOLD (USER INI)");
  src.add(";ENDFOLD (INI)");
  src.add("");
  src.add(std::string("PTP ") + kHomeName + " ; home");
  src.add("WAIT SEC 0 ; stop the advance run: the output switches at home");
  src.add(out_n + " = FALSE ; gripper open");
  src.add("WAIT SEC " + fixed(st.gripper_wait, 2));
  const auto& points = program.points;
  const std::size_t placements = plan.layout.placements.size();
  double cdis = program.follows_trajectory ? 0.0 : -1.0;  // the $APO.CDIS in force [mm]
  bool slowed = false;                                       // a zone's speeds are in force
  std::array<double, robot::kAxes> axis_speed{};
  for (std::size_t j = 0; j < axis_speed.size(); ++j) axis_speed[j] = st.speed_percent / 100.0 * model.limits()[j].max_speed;
  // The speeds of a reduced-speed zone before a move that passes one, the usual ones after.
  const auto zone_speed = [&](const ProgramPoint& p, const std::string& indent) {
    if (p.max_tcp_speed > 0.0 && !slowed) {
      const double ptp = st.speed_percent * joint_fraction_for(in, axis_speed, p.max_tcp_speed);
      src.add(indent + "$VEL.CP = " + fixed(std::min(p.max_tcp_speed, cp_speed(st, model)), 3) + " ; [m/s] inside the zone " +
              ascii(p.zone));
      src.add(indent + "BAS (#VEL_PTP," + fixed(std::max(0.1, std::floor(ptp * 10.0) / 10.0), 1) +
              " ) ; [%] no axis motion can move the TCP faster than the zone allows");
      slowed = true;
    } else if (p.max_tcp_speed == 0.0 && slowed) {
      src.add(indent + "$VEL.CP = " + fixed(cp_speed(st, model), 3) + " ; [m/s] out of the zone again");
      src.add(indent + "BAS (#VEL_PTP," + fixed(st.speed_percent, 1) + " )");
      slowed = false;
    }
  };
  for (std::size_t j = 0; j < points.size(); ++j) {
    const ProgramPoint& p = points[j];
    if (p.home) continue;  // the move home ends the program below
    if (p.placement >= 0 && (j == 0 || points[j - 1].placement != p.placement)) {
      src.add("");
      src.add(";FOLD placement " + std::to_string(p.placement + 1) + " of " + std::to_string(placements) + ": " +
              ascii(p.object));
    }
    zone_speed(p, "  ");
    if (program.follows_trajectory && p.blended && std::abs(p.blend * 1000.0 - cdis) > 1e-9) {
      cdis = p.blend * 1000.0;
      src.add("  $APO.CDIS = " + fixed(cdis, 1) + " ; [mm] the blend radius checked at " + p.name);
    }
    std::string line = to_string(p.kind) + " " + p.name;
    // A trajectory's blends are TCP distances, which KSS applies to PTP and LIN alike (C_DIS).
    if (p.blended) line += p.kind == MoveKind::kPtp && !program.follows_trajectory ? " C_PTP" : " C_DIS";
    const std::string words = program.follows_trajectory
                                  ? point_words(p)
                                  : step_words(plan.motions[static_cast<std::size_t>(p.keyframe)]);
    src.add("  " + line + " ; " + ascii(words));
    if (p.gripper_after) {
      src.add("  WAIT SEC 0 ; stop the advance run: the gripper acts only once the robot stands here");
      src.add("  " + out_n + (p.gripper_closed ? " = TRUE ; " : " = FALSE ; ") + gripper_words(p));
      src.add("  WAIT SEC " + fixed(st.gripper_wait, 2));
    }
    if (p.placement >= 0 && (j + 1 == points.size() || points[j + 1].placement != p.placement)) src.add(";ENDFOLD");
  }
  src.add("");
  if (!points.empty() && points.back().home) zone_speed(points.back(), "");
  src.add(std::string("PTP ") + kHomeName + " ; home");
  src.add("END");

  // ---- .dat
  Lines dat;
  dat.add("&ACCESS RVP");
  dat.add("&REL 1");
  dat.add("DEFDAT " + ctx.name);
  dat.add(";FOLD mortar export");
  dat.add(";  Points of " + ctx.name + ".src; plan checksum " + ctx.checksum);
  dat.add(";  E6POS: TCP pose in $BASE [mm, deg], S = Status, T = Turn");
  dat.add(";ENDFOLD");
  dat.add("DECL E6AXIS " + std::string(kHomeName) + "={" + axis_text(model.home()) + kExternalAxes + "}");
  dat.add("DECL FRAME XMORTAR_BASE={" + frame_text(pose_to_krl(robot.X_WB.inverse(Eigen::Isometry))) + "}");
  dat.add("DECL FRAME XMORTAR_TOOL={" + frame_text(pose_to_krl(X_flange_tool0() * robot.X_FT)) + "}");
  for (const ProgramPoint& p : points) {
    if (p.home) continue;
    const int status = status_bits(model, p.joints);
    const int turn = turn_bits(p.joints);
    std::string what = ascii(p.object) + " " + p.step;
    if (program.follows_trajectory && p.keyframe >= 0) {
      what += " (keyframe " + std::to_string(p.keyframe + 1) + ": " +
              plan::to_string(plan.motions[static_cast<std::size_t>(p.keyframe)].step) + ")";
    }
    dat.add("; " + what + ", gripper " + (p.gripper_closed ? "closed" : "open") + "; S " + bit_string(status, 3) +
            " T " + bit_string(turn, 6) + "; joints " + axis_text(p.joints));
    dat.add("DECL E6POS " + p.name + "={" + frame_text(pose_to_krl(p.X_W_tcp)) + ",S " + std::to_string(status) +
            ",T " + std::to_string(turn) + kExternalAxes + "}");
  }
  dat.add("ENDDAT");
  return {{ctx.name + ".src", src.text}, {ctx.name + ".dat", dat.text}};
}

namespace {

std::string status_words(int s) {
  std::string w = "Status " + bit_string(s, 3) + ": ";
  w += (s & 1) ? "overhead" : "basic area";
  w += (s & 2) ? ", elbow up" : ", elbow down";
  w += (s & 4) ? ", wrist flipped (A5 < 0)" : ", A5 ≥ 0";
  return w;
}

class KrlWriter final : public Writer {
 public:
  Format format() const override { return Format::kKrl; }
  std::string_view language() const override { return "krl"; }

  void check(const WriteContext& ctx, Findings& f) const override {
    const ExportInput& in = *ctx.in;
    const Settings& st = ctx.settings;
    if (st.gripper_output < 1 || st.gripper_output > 4096) {
      f.error("The gripper output " + std::to_string(st.gripper_output) +
              " does not exist on a KUKA controller: $OUT numbers run from 1 to 4096.", "settings.gripper_output");
    }
    if (!st.program_name.empty()) {
      if (const auto why = krl_name_problem(st.program_name); !why.empty()) {
        f.error("KRL cannot use the program name '" + ascii(st.program_name) + "': " + why + ".", "settings.program_name");
      }
    }
    const robot::RobotModel& model = *in.model;
    LineRules rules{"LIN", "$VEL.CP", [&model](const robot::Joints& q) { return status_bits(model, q); }, status_words};
    check_lines(ctx, rules, f);
    // What KRL comments cannot carry: they are ASCII.
    const ProgramPoints program = program_points(in);
    if (!program.follows_trajectory) {
      f.warning("The plan has no timed, collision-checked trajectory, so the KRL program moves through its "
                "keyframes and the controller's path between them was not checked: run it in T1 first.");
    }
    bool non_ascii = has_non_ascii(in.scene_name) || has_non_ascii(ctx.provenance.scene_file);
    for (const auto& t : in.conversation) non_ascii = non_ascii || has_non_ascii(t.said);
    for (const auto& m : in.plan->motions) non_ascii = non_ascii || has_non_ascii(m.object);
    if (non_ascii) {
      f.warning("Some names or words hold characters KRL files cannot carry; they are written as '?' in the "
                "program's comments.");
    }
    if (st.program_name.empty() && !ctx.provenance.scene_file.empty() &&
        krl_name_from(stem(ctx.provenance.scene_file)) != stem(ctx.provenance.scene_file)) {
      f.warning("The program is called '" + ctx.name + "': KRL names hold at most 24 letters, digits or '_'.",
                "settings.program_name");
    }
  }

  std::vector<File> write(const WriteContext& ctx) const override { return write_krl(ctx); }
};

}  // namespace

const Writer& krl_writer() {
  static const KrlWriter writer;
  return writer;
}

}  // namespace mortar::robot_program::internal
