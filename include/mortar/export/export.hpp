#pragma once
// Robot programs from an approved plan: one writer per controller language, chosen through the
// scene's robot description — KUKA KRL (.src + .dat), ABB RAPID (.mod), Universal Robots
// URScript (.script) — and JSON / CSV for ROS-style or custom cells, for any robot. A preflight
// runs first: the vendor-neutral checks (approval, reach, limits, checksum), then the writer's
// own rules; it explains, in plain words, whatever the target cannot do or express, and
// nothing is written unless it passes. The writers get a checked plan and the robot set-up
// (ExportInput), not a session.
//
// `export` is a C++ keyword, so the module's namespace is mortar::robot_program.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/robot/kinematics.hpp"
#include "mortar/session/session.hpp"

namespace mortar::robot_program {

enum class Format { kKrl, kRapid, kUrscript, kJson, kCsv };
std::string to_string(Format f);
// "krl", "rapid", "urscript", "json", "csv" (case-insensitive); nullopt for anything else.
std::optional<Format> parse_format(std::string_view text);
// The formats a robot's programs can be written in: its controller's language (from its
// description), then json and csv.
std::vector<Format> formats_for(const robot::RobotDescription& robot);
// "rapid, json or csv"
std::string formats_text(const std::vector<Format>& formats);

struct Settings {
  // [%] of the robot's maximum: the axis speed of joint moves (KRL BAS(#VEL_PTP, p), URScript
  // movej) and the TCP speed of straight lines (p% of the description's max_tcp_speed). 1…100.
  double speed_percent = 30.0;
  // The gripper's digital output: KRL $OUT[n] (1…4096), URScript set_digital_out(n) (0…7); on
  // closes the gripper, off opens it. RAPID uses gripper_signal.
  int gripper_output = 1;
  std::string gripper_signal = "doGripper";  // RAPID: the digital output signal's name
  double tool_mass = 2.0;           // [kg] the gripper, for RAPID's tooldata and URScript's payload
  double gripper_wait = 0.5;        // [s] WAIT SEC after each gripper action
  double blend_distance = 0.05;     // [m] $APO.CDIS on passing points (approach, lift)
  double sample_period = 0.05;      // [s] between trajectory samples in JSON and CSV
  // KRL program name (DEF name and file stem). Empty: derived from the scene file's stem (or
  // the scene name). KRL names are ≤ 24 characters: letters, digits, '_', not a digit first.
  std::string program_name;
};

// KRL identifiers (names of programs, points, variables) hold at most this many characters.
inline constexpr std::size_t kKrlNameLimit = 24;

// Where the plan came from, recorded in the program header.
struct Provenance {
  std::string scene_file;    // as the user gave it ("examples/scenes/brick_wall.json"); may be ""
  std::string session_file;  // the session file the plan was loaded from; may be ""
};

// What the preflight found: mortar's one diagnostics type (core/diagnostics.hpp), each problem
// about a field or object ("settings.speed_percent", "motions[7]", a program point "XP12").
// Errors stop the export; warnings are told to the user and written into the program header.
using Preflight = Diagnostics;

// One line of the conversation, for the program's header.
struct ConversationLine {
  int number = 0;
  std::string said;
  std::string status;  // "ok", "rejected", …
};

// What a program is made from: the checked plan and the robot set-up, nothing else of a session.
struct ExportInput {
  const session::Plan* plan = nullptr;      // layout, motions, trajectory (not owned)
  scene::RobotSetup robot;                  // model name, base, tool
  const robot::RobotModel* model = nullptr; // the registry's model of robot.model
  std::string scene_name;
  std::vector<ConversationLine> conversation;
  bool approved = false;

  robot::Arm arm() const { return robot::Arm(*model, robot.X_WB, robot.X_FT); }
};
// The export input of a session's current plan (the session must outlive it).
ExportInput export_input(const session::Session& s);

// Checks what the robot and the target format need. Vendor-neutral: a plan to export, the format
// fits the robot, settings in range, every motion within the limits and reached by its joints.
// Then the writer's rules, e.g. for KRL: no arm-configuration (Status) change and no axis over
// its speed limit along LIN moves, a $OUT the controller has, names KRL can hold.
Preflight preflight(const ExportInput& in, Format format, const Settings& settings,
                    const Provenance& provenance = {});
Preflight preflight(const session::Session& s, Format format, const Settings& settings,
                    const Provenance& provenance = {});

struct File {
  std::string name;  // file name only ("brick_wall.src")
  std::string text;
};
struct Program {
  Format format = Format::kKrl;
  std::vector<File> files;
  Preflight preflight;  // the warnings that came with it
};

// The program for the plan. Fails with kRejected ("The plan has not been approved…") unless the
// plan is approved, with kUsage when the format does not fit the robot (naming those that do),
// and with kInfeasible listing every preflight error.
Expected<Program> generate(const ExportInput& in, Format format, const Settings& settings,
                           const Provenance& provenance = {});
Expected<Program> generate(const session::Session& s, Format format, const Settings& settings,
                           const Provenance& provenance = {});

// Writes every file of `program` into `dir` (created when missing), all or nothing
// (core/atomic_files.hpp): on any failure the folder is left as it was. Fails with kBadInput
// naming the file and the reason (a read-only old file, a folder in the way, a full disk).
Status write_program(const Program& program, const std::string& dir);

// The program name used for the files: the setting, or one derived from the provenance/scene.
std::string program_name(const ExportInput& in, const Settings& settings, const Provenance& provenance);

// The canonical text of the plan (robot set-up, placements, motions at fixed precision) and its
// checksum "fnv1a64:<16 hex digits>" (FNV-1a, 64 bit, over that text). The same plan always
// gives the same checksum, whatever the output format.
std::string canonical_plan_text(const ExportInput& in);
std::string plan_checksum(const ExportInput& in);
std::string plan_checksum(const session::Session& s);
// FNV-1a, 64 bit.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace mortar::robot_program
