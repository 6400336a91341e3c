// mortar export: an approved plan as a robot program (KUKA KRL, JSON or CSV).
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mortar/core/utf8.hpp"
#include "mortar/export/export.hpp"

#if __has_include("mortar/session/session_io.hpp")
#include "mortar/session/session_io.hpp"
#define MORTAR_EXPORT_HAS_SESSION_FILES 1
#endif

namespace mortar::app {

namespace {

struct ExportOptions {
  std::string session;
  std::string scene;
  std::string model;  // an IFC file in place of the scene's building_model
  std::vector<std::string> say;
  std::string format;
  std::string out;
  bool approve = false;
  int gripper_output = 1;
  double speed = 30.0;
  std::string name;
};

int run_export(const ExportOptions& o) {
  if (o.session.empty() == o.scene.empty()) {
    std::cerr << "mortar export: give either --session FILE or --scene FILE with --say, not "
              << (o.session.empty() ? "neither" : "both") << ".\n";
    return kExitUsage;
  }
  if (!o.scene.empty() && o.say.empty()) {
    std::cerr << "mortar export: --scene needs at least one --say with the instructions to plan.\n";
    return kExitUsage;
  }
  if (!o.session.empty() && !o.say.empty()) {
    std::cerr << "mortar export: --say goes with --scene; a session file already holds its conversation.\n";
    return kExitUsage;
  }
  const auto format = robot_program::parse_format(o.format);
  if (!format) {
    std::cerr << "mortar export: --format must be krl, rapid, urscript, json or csv, not '" << o.format << "'.\n";
    return kExitUsage;
  }
  std::optional<session::Session> s;
  robot_program::Provenance provenance;
  if (!o.session.empty()) {
    if (o.approve) {
      std::cerr << "mortar export: --approve goes with --scene/--say; a saved session's plan is approved in the "
                   "studio, where the person who checked it approves it.\n";
      return kExitUsage;
    }
#ifdef MORTAR_EXPORT_HAS_SESSION_FILES
    Diagnostics diag;
    auto loaded = session::load_session_file(o.session, diag);
    if (!loaded) {
      for (const auto& line : diag.lines(o.session)) std::cerr << line << "\n";
      if (diag.empty()) std::cerr << o.session << ": " << loaded.error().message() << "\n";
      return kExitBadInput;
    }
    s.emplace(std::move(*loaded));
    provenance.session_file = repair_utf8(o.session);  // written into the program as text
#else
    std::cerr << "mortar export: --session is not available in this build (session files come with the studio); "
                 "use --scene FILE --say TEXT instead.\n";
    return kExitUsage;
#endif
  } else {
    auto scene = load_scene_or_report(o.scene, false, o.model);
    if (!scene) return kExitBadInput;
    provenance.scene_file = repair_utf8(o.scene);  // written into the program as text
    s.emplace(std::move(*scene));
    execute::Settings motion;
    motion.speed = o.speed / 100.0;
    s->set_motion(motion);
    for (const auto& text : o.say) {
      const session::Turn& t = s->say(text);
      if (t.status != session::Status::kOk) {
        std::cerr << "mortar export: turn " << t.number << " (\"" << t.said << "\") did not plan: " << t.message
                  << "\nNothing was written.\n";
        return kExitTurnFailed;
      }
    }
  }
  // The format must fit the scene's robot: its controller's language, json or csv.
  if (const auto fitting = robot_program::formats_for(s->scene().robot_model().description());
      std::find(fitting.begin(), fitting.end(), *format) == fitting.end()) {
    std::cerr << "mortar export: --format " << robot_program::to_string(*format) << " does not fit the scene's robot, the "
              << s->scene().robot_model().description().title << ": use --format "
              << robot_program::formats_text(fitting) << ".\n";
    return kExitUsage;
  }
  if (o.approve) {
    if (auto ok = s->approve(); !ok) {
      std::cerr << "mortar export: " << ok.error().message() << " Nothing was written.\n";
      return kExitTurnFailed;
    }
  }
  if (!s->approved()) {
    std::cerr << "mortar export: the plan has not been approved, and only an approved plan is exported. "
              << (o.session.empty()
                      ? "Check it with 'mortar plan', then run this again with --approve (or approve it in the studio). "
                      : "Open the session in the studio, check the plan and approve it, then export again. ")
              << "Nothing was written.\n";
    return kExitTurnFailed;
  }
  robot_program::Settings settings;
  settings.speed_percent = o.speed;
  settings.gripper_output = o.gripper_output;
  settings.program_name = o.name;
  auto program = robot_program::generate(*s, *format, settings, provenance);
  if (!program) {
    // Every preflight problem on its own line.
    const auto pf = robot_program::preflight(*s, *format, settings, provenance);
    if (pf.ok()) {
      std::cerr << "mortar export: " << program.error().message() << "\n";
    } else {
      std::cerr << "mortar export: the " << robot_program::to_string(*format)
                << " program was not written; the preflight found:\n";
      for (const auto& e : pf.errors()) std::cerr << "  - " << e << "\n";
    }
    return kExitTurnFailed;
  }
  for (const auto& w : program->preflight.warnings()) std::cerr << "mortar export: note: " << w << "\n";
  if (auto ok = robot_program::write_program(*program, o.out); !ok) {
    std::cerr << ok.error().message() << "\n";
    return kExitUsage;
  }
  for (const auto& f : program->files) std::cout << "Wrote " << o.out << "/" << f.name << "\n";
  std::cout << "Plan checksum " << robot_program::plan_checksum(*s) << "\n";
  return kExitOk;
}

}  // namespace

Action add_export_command(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* cmd = app.add_subcommand("export", "Write an approved plan as a robot program (KUKA KRL, ABB RAPID, URScript, JSON, CSV)");
  cmd->footer(
      "\nOnly an approved plan is exported. A plan made here from --scene and --say is approved with\n"
      "--approve; without it nothing is written (exit 4). A preflight runs before anything is written\n"
      "and explains what the robot or the format cannot do (exit 4).\n\n"
      "Formats:\n"
      "  krl       <name>.src and <name>.dat for KUKA arms (mm, degrees, E6POS with Status/Turn)\n"
      "  rapid     <name>.mod for ABB arms (mm, quaternions, robtargets with confdata, MoveJ/MoveL)\n"
      "  urscript  <name>.script for Universal Robots arms (metres, radians, movej joints, movel poses)\n"
      "  The scene's robot decides which of these three fits; json and csv fit every robot.\n"
      "  json      <name>.json: keyframes (and the trajectory when the plan has one), robot set-up, provenance\n"
      "  csv       <name>.csv: one joint waypoint per row, home first and last (degrees, metres)\n\n"
      "Exit status: 0 written, 2 usage error, 3 bad scene file, 4 a turn failed, the plan is not\n"
      "approved, or the preflight found a problem.\n\n"
      "Example:\n  mortar export --scene examples/scenes/brick_wall.json \\\n"
      "    --say \"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.\" \\\n"
      "    --approve --format krl --out out/");
  cmd->add_option("--session", o->session, "A saved session file (its plan must be approved)");
  cmd->add_option("--scene", o->scene, "Scene file (JSON, CONTRACT §3)")->check(CLI::ExistingFile);
  cmd->add_option("--say", o->say, "An instruction in plain English (repeat for more turns)");
  cmd->add_option("--format", o->format, "krl, rapid, urscript, json or csv")->required();
  cmd->add_option("--out", o->out, "Folder to write the program into (created if missing)")->required();
  cmd->add_flag("--approve", o->approve, "Approve the plan made from --scene/--say (scripted use)");
  cmd->add_option("--gripper-output", o->gripper_output, "Output that closes the gripper: KUKA $OUT[N], UR digital out N (default 1)");
  add_speed_option(cmd, o->speed);
  add_model_option(cmd, o->model);
  cmd->add_option("--name", o->name, "Program name (default: the scene file's name; at most 24 characters)");
  return [o] { return run_export(*o); };
}

}  // namespace mortar::app
