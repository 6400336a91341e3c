// The export entry points: the approval gate, the preflight, dispatch to the writers, and
// writing the files.
#include "mortar/export/export.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mortar/core/atomic_files.hpp"
#include "mortar/core/utf8.hpp"
#include "mortar/export/krl.hpp"
#include "mortar/plan/motion.hpp"
#include "text.hpp"
#include "writers.hpp"

namespace mortar::robot_program {

using internal::fixed;
using internal::Move;
using internal::MoveKind;

std::string to_string(Format f) {
  switch (f) {
    case Format::kKrl: return "krl";
    case Format::kJson: return "json";
    case Format::kCsv: return "csv";
  }
  return "krl";
}

std::optional<Format> parse_format(std::string_view text) {
  std::string t(text);
  for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (t == "krl") return Format::kKrl;
  if (t == "json") return Format::kJson;
  if (t == "csv") return Format::kCsv;
  return std::nullopt;
}

std::string to_string(Finding::Severity s) { return s == Finding::Severity::kError ? "error" : "warning"; }

bool Preflight::ok() const {
  return std::none_of(findings.begin(), findings.end(),
                      [](const Finding& f) { return f.severity == Finding::Severity::kError; });
}

std::vector<std::string> Preflight::errors() const {
  std::vector<std::string> out;
  for (const auto& f : findings)
    if (f.severity == Finding::Severity::kError) out.push_back(f.message);
  return out;
}

std::vector<std::string> Preflight::warnings() const {
  std::vector<std::string> out;
  for (const auto& f : findings)
    if (f.severity == Finding::Severity::kWarning) out.push_back(f.message);
  return out;
}

std::string program_name(const session::Session& s, const Settings& settings, const Provenance& provenance) {
  if (!settings.program_name.empty()) return settings.program_name;
  const std::string from = !provenance.scene_file.empty()     ? internal::stem(provenance.scene_file)
                           : !provenance.session_file.empty() ? internal::stem(provenance.session_file)
                                                              : s.scene().name();
  return internal::krl_name_from(from.empty() ? "mortar_plan" : from);
}

namespace {

// Conservative orientation speed of LIN moves at 100 % [deg/s] ($VEL.ORI1, $VEL.ORI2).
constexpr double kMaxOriSpeed = 200.0;
// Path sampling of the LIN checks: one sample per this much travel [m] or turn [deg].
constexpr double kSampleStep = 0.005;
constexpr double kSampleTurnDeg = 0.5;
constexpr int kMaxSamples = 4000;
// A jump of any axis larger than this between two samples 5 mm apart is a configuration flip.
constexpr double kJumpLimit = deg_to_rad(20.0);

struct Findings {
  std::vector<Finding>& out;
  void error(std::string m) { out.push_back({Finding::Severity::kError, std::move(m)}); }
  void warning(std::string m) { out.push_back({Finding::Severity::kWarning, std::move(m)}); }
};

std::string deg(double rad, int decimals = 1) { return fixed(rad_to_deg(rad), decimals) + "°"; }

std::string what_move(const internal::ProgramPoint& p) {
  return "the LIN move to " + p.name + " (" + (p.object.empty() ? "" : p.object + ", ") + p.step + ")";
}

std::string status_words(int s) {
  std::string w = bit_string(s, 3) + ": ";
  w += (s & 1) ? "overhead" : "basic area";
  w += (s & 2) ? ", elbow up" : ", elbow down";
  w += (s & 4) ? ", wrist flipped (A5 < 0)" : ", A5 ≥ 0";
  return w;
}

// Follows a LIN move the way the controller does: position along the line, orientation turned
// about one axis, the configuration closest to the one before at every sample.
void check_lin(const robot::Arm& arm, const Pose& X_from, const robot::Joints& q_from, const internal::ProgramPoint& to,
               const Settings& settings, Findings& f) {
  const robot::RobotModel& model = arm.model();
  const Vec3 p0 = X_from.translation(), p1 = to.X_W_tcp.translation();
  const Eigen::Quaterniond r0(X_from.linear()), r1(to.X_W_tcp.linear());
  const double length = (p1 - p0).norm();
  const double turn = r0.angularDistance(r1);
  if (length < 1e-9 && turn < 1e-9) return;  // stays where it is
  const int n = std::clamp(static_cast<int>(std::ceil(std::max(length / kSampleStep, rad_to_deg(turn) / kSampleTurnDeg))),
                           1, kMaxSamples);
  const int status0 = status_bits(model, q_from);
  const double v_cp = internal::cp_speed(settings);
  const double v_ori = deg_to_rad(kMaxOriSpeed * settings.speed_percent / 100.0);
  robot::Joints q = q_from;
  double worst_ratio = 0.0;  // needed axis speed / its limit
  int worst_axis = 0;
  double worst_speed = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const Pose X = make_pose(p0 + s * (p1 - p0), r0.slerp(s, r1).toRotationMatrix());
    auto sol = arm.solve(X, q);
    const int pct = static_cast<int>(std::lround(100.0 * s));
    if (!sol) {
      f.error("The robot cannot follow " + what_move(to) + ": " + std::to_string(pct) +
              "% of the way along the straight line " + sol.error().message() +
              ". A PTP move there, or a different path in the plan, is needed.");
      return;
    }
    const robot::Joints& qn = *sol;
    const int st = status_bits(model, qn);
    if (st != status0) {
      f.error("The arm configuration changes along " + what_move(to) + ", " + std::to_string(pct) +
              "% of the way: Status " + status_words(status0) + " becomes " + status_words(st) +
              ". A LIN move keeps its starting configuration, so the controller would stop there.");
      return;
    }
    const double dt = std::max(length / n / v_cp, turn / n / v_ori);  // [s] per sample
    for (int i = 0; i < robot::kAxes; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      const double step = std::abs(qn[ui] - q[ui]);
      if (step > kJumpLimit) {
        f.error("The arm passes a singularity along " + what_move(to) + ", " + std::to_string(pct) +
                "% of the way: A" + std::to_string(i + 1) + " would jump " + deg(step) +
                " within 5 mm of the path. The controller cannot follow that in a LIN move.");
        return;
      }
      const double ratio = step / dt / model.limits()[ui].max_speed;
      if (ratio > worst_ratio) {
        worst_ratio = ratio;
        worst_axis = i;
        worst_speed = step / dt;
      }
    }
    q = qn;
  }
  if (worst_ratio > 1.0) {
    const double max_pct = std::floor(settings.speed_percent / worst_ratio);
    const auto& lim = model.limits()[static_cast<std::size_t>(worst_axis)];
    f.error("The speed is over the limit along " + what_move(to) + ": at $VEL.CP " +
            fixed(v_cp, 2) + " m/s, A" + std::to_string(worst_axis + 1) + " would turn at " +
            fixed(rad_to_deg(worst_speed), 0) + " °/s, over its " + fixed(rad_to_deg(lim.max_speed), 0) +
            " °/s limit. " +
            (max_pct >= 1.0 ? "Lower the speed to " + fixed(max_pct, 0) + "% or less."
                            : "No speed setting avoids it: the path runs too close to a singularity."));
  }
  for (int i = 0; i < robot::kAxes; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (std::abs(q[ui] - to.joints[ui]) > 1e-3) {
      f.warning("After " + what_move(to) + " the controller stands with A" + std::to_string(i + 1) +
                " at " + deg(q[ui]) + ", the plan has " + deg(to.joints[ui]) +
                " (the same pose, another turn of the axis).");
      break;
    }
  }
}

void check_settings(const Settings& st, Format format, Findings& f) {
  if (!(st.speed_percent >= 1.0 && st.speed_percent <= 100.0)) {
    f.error("The speed " + fixed(st.speed_percent, 1) +
            "% is over the limits: it is a share of the robot's maximum speed, from 1% to 100%.");
  }
  if (st.gripper_output < 1 || st.gripper_output > 4096) {
    f.error("The gripper output " + std::to_string(st.gripper_output) +
            " does not exist on a KUKA controller: $OUT numbers run from 1 to 4096.");
  }
  if (!(st.gripper_wait >= 0.0 && st.gripper_wait <= 60.0)) {
    f.error("The gripper wait " + fixed(st.gripper_wait, 2) + " s is out of range: use 0 to 60 s.");
  }
  if (!(st.blend_distance >= 0.0 && st.blend_distance <= 0.5)) {
    f.error("The blending distance " + fixed(st.blend_distance, 3) + " m is out of range: use 0 to 0.5 m.");
  }
  if (format == Format::kKrl && !st.program_name.empty()) {
    if (const auto why = internal::krl_name_problem(st.program_name); !why.empty()) {
      f.error("KRL cannot use the program name '" + internal::ascii(st.program_name) + "': " + why + ".");
    }
  } else if (!st.program_name.empty() && !is_valid_utf8(st.program_name)) {
    f.error("The program name is not UTF-8 text (byte " + byte_hex(st.program_name, invalid_utf8_at(st.program_name)) +
            "); give it in plain letters.");
  } else if (!st.program_name.empty()) {
    // The name becomes the file name inside --out, and nothing may be written outside it.
    if (const auto why = plain_file_name_problem(st.program_name + ".x"); !why.empty() ||
        st.program_name == "." || st.program_name == "..") {
      f.error("The program name '" + internal::ascii(st.program_name) + "' is not a plain file name: " +
              (why.empty() ? std::string("it names a folder") : why) +
              ". Give a name without '/' (the files go into --out).");
    }
  }
}

}  // namespace

Preflight preflight(const session::Session& s, Format format, const Settings& settings, const Provenance& provenance) {
  Preflight result;
  Findings f{result.findings};
  const session::Plan& plan = s.plan();
  if (plan.motions.empty()) {
    f.error("There is no plan to export yet: describe what to build first.");
    return result;
  }
  check_settings(settings, format, f);
  const robot::Arm arm = plan::make_arm(s.scene());
  if (s.scene().robot().model != arm.model().name()) {
    f.error("The scene's robot is '" + internal::ascii(s.scene().robot().model) +
            "', and only the KUKA KR 60-3 (kuka_kr60_3) can be exported.");
    return result;
  }
  // Every keyframe: within the joint limits, and its joints really reach its TCP pose.
  for (std::size_t i = 0; i < plan.motions.size(); ++i) {
    const plan::Motion& m = plan.motions[i];
    if (!arm.model().within_limits(m.joints, 1e-9)) {
      f.error("Motion " + std::to_string(i + 1) + " (" + m.object + ", " + plan::to_string(m.step) +
              ") puts an axis beyond its limit; plan again before exporting.");
    }
    const Pose X = arm.tcp_pose(m.joints);
    if (position_error(X, m.X_W_tcp) > 1e-5 || rotation_error(X, m.X_W_tcp) > 1e-5) {
      f.error("Motion " + std::to_string(i + 1) + " (" + m.object + ", " + plan::to_string(m.step) +
              ") has joints that do not reach its TCP pose; plan again before exporting.");
    }
  }
  if (!result.ok()) return result;
  // The moves the program makes: LIN ones must be followable at the speed asked for.
  const robot::Joints home = arm.model().home();
  const internal::ProgramPoints program = internal::program_points(s);
  for (std::size_t j = 0; j < program.points.size(); ++j) {
    const internal::ProgramPoint& to = program.points[j];
    if (to.kind != MoveKind::kLin) continue;
    const Pose X_from = j == 0 ? arm.tcp_pose(home) : program.points[j - 1].X_W_tcp;
    const robot::Joints& q_from = j == 0 ? home : program.points[j - 1].joints;
    check_lin(arm, X_from, q_from, to, settings, f);
  }
  // What KRL comments cannot carry: they are ASCII.
  if (format == Format::kKrl) {
    if (!program.follows_trajectory) {
      f.warning("The plan has no timed, collision-checked trajectory, so the KRL program moves through its "
                "keyframes and the controller's path between them was not checked: run it in T1 first.");
    }
    bool non_ascii = internal::has_non_ascii(s.scene().name()) || internal::has_non_ascii(provenance.scene_file);
    for (const auto& t : s.turns()) non_ascii = non_ascii || internal::has_non_ascii(t.said);
    for (const auto& m : plan.motions) non_ascii = non_ascii || internal::has_non_ascii(m.object);
    if (non_ascii) {
      f.warning("Some names or words hold characters KRL files cannot carry; they are written as '?' in the "
                "program's comments.");
    }
    const std::string name = program_name(s, settings, provenance);
    if (settings.program_name.empty() && !provenance.scene_file.empty() &&
        internal::krl_name_from(internal::stem(provenance.scene_file)) != internal::stem(provenance.scene_file)) {
      f.warning("The program is called '" + name + "': KRL names hold at most 24 letters, digits or '_'.");
    }
  }
  return result;
}

Expected<Program> generate(const session::Session& s, Format format, const Settings& settings,
                           const Provenance& provenance) {
  if (!s.approved()) {
    return Error(ErrorCode::kRejected,
                 s.plan().motions.empty()
                     ? "There is no plan to export yet: describe what to build, check the plan, then approve it."
                     : "The plan has not been approved, and only an approved plan is exported: check it, then "
                       "approve it (in the studio, or with --approve on the command line).");
  }
  Program program;
  program.format = format;
  program.preflight = preflight(s, format, settings, provenance);
  if (!program.preflight.ok()) {
    const auto errors = program.preflight.errors();
    std::string msg = "The " + to_string(format) + " program was not written: ";
    for (std::size_t i = 0; i < errors.size(); ++i) msg += (i ? " " : "") + errors[i];
    return Error(ErrorCode::kInfeasible, msg);
  }
  internal::WriteContext ctx;
  ctx.session = &s;
  ctx.settings = settings;
  ctx.provenance = provenance;
  ctx.name = program_name(s, settings, provenance);
  ctx.checksum = plan_checksum(s);
  ctx.warnings = program.preflight.warnings();
  switch (format) {
    case Format::kKrl: program.files = internal::write_krl(ctx); break;
    case Format::kJson: program.files = internal::write_json(ctx); break;
    case Format::kCsv: program.files = internal::write_csv(ctx); break;
  }
  return program;
}

Status write_program(const Program& program, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Error(ErrorCode::kBadInput, dir + ": cannot create the folder (" + ec.message() + ")");
  // All files of a program or none: a controller must never load a new .src beside an old .dat.
  std::vector<NamedText> files;
  for (const File& file : program.files) files.push_back({file.name, file.text});
  if (auto ok = write_files_atomically(dir, files); !ok) return Error(ErrorCode::kBadInput, ok.error().message());
  return Ok{};
}

}  // namespace mortar::robot_program
