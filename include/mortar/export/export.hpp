#pragma once
// Robot programs from an approved plan: KUKA KRL (.src + .dat) for the KR 60-3, and JSON / CSV
// for ROS-style or custom cells. A preflight runs first and explains, in plain words, whatever
// the target cannot do or express; nothing is written unless it passes.
//
// `export` is a C++ keyword, so the module's namespace is mortar::robot_program.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/session/session.hpp"

namespace mortar::robot_program {

enum class Format { kKrl, kJson, kCsv };
std::string to_string(Format f);
// "krl", "json", "csv" (case-insensitive); nullopt for anything else.
std::optional<Format> parse_format(std::string_view text);

struct Settings {
  // [%] of the robot's maximum: PTP axis speed (BAS(#VEL_PTP, p)) and the CP speed of LIN moves
  // ($VEL.CP = p% of kMaxCpSpeed). 1…100.
  double speed_percent = 30.0;
  int gripper_output = 1;           // $OUT[n]: TRUE closes the gripper, FALSE opens it. 1…4096
  double gripper_wait = 0.5;        // [s] WAIT SEC after each gripper action
  double blend_distance = 0.05;     // [m] $APO.CDIS on passing points (approach, lift)
  double sample_period = 0.05;      // [s] between trajectory samples in JSON and CSV
  // KRL program name (DEF name and file stem). Empty: derived from the scene file's stem (or
  // the scene name). KRL names are ≤ 24 characters: letters, digits, '_', not a digit first.
  std::string program_name;
};

// The KR 60-3's Cartesian speed limit for CP motions ($VEL_MA.CP) [m/s].
inline constexpr double kMaxCpSpeed = 2.0;
// KRL identifiers (names of programs, points, variables) hold at most this many characters.
inline constexpr std::size_t kKrlNameLimit = 24;

// Where the plan came from, recorded in the program header.
struct Provenance {
  std::string scene_file;    // as the user gave it ("examples/scenes/brick_wall.json"); may be ""
  std::string session_file;  // the session file the plan was loaded from; may be ""
};

// One problem the preflight found, in plain words. Errors stop the export; warnings are told
// to the user and written into the program header.
struct Finding {
  enum class Severity { kError, kWarning };
  Severity severity = Severity::kError;
  std::string message;
};
std::string to_string(Finding::Severity s);

struct Preflight {
  std::vector<Finding> findings;
  bool ok() const;                    // no errors
  std::vector<std::string> errors() const;
  std::vector<std::string> warnings() const;
};

// Checks what the target format and the robot need: reachable poses within the joint limits;
// no arm-configuration (Status) change and no axis over its speed limit along LIN moves; a
// speed setting within 1…100%; a gripper output the controller has; names KRL can hold.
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

// The program for the session's current plan. Fails with kRejected ("The plan has not been
// approved…") unless the plan is approved, and with kInfeasible listing every preflight error.
Expected<Program> generate(const session::Session& s, Format format, const Settings& settings,
                           const Provenance& provenance = {});

// Writes every file of `program` into `dir` (created when missing), all or nothing
// (core/atomic_files.hpp): on any failure the folder is left as it was. Fails with kBadInput
// naming the file and the reason (a read-only old file, a folder in the way, a full disk).
Status write_program(const Program& program, const std::string& dir);

// The program name used for the files: the setting, or one derived from the provenance/scene.
std::string program_name(const session::Session& s, const Settings& settings,
                         const Provenance& provenance);

// The canonical text of the plan (robot set-up, placements, motions at fixed precision) and its
// checksum "fnv1a64:<16 hex digits>" (FNV-1a, 64 bit, over that text). The same plan always
// gives the same checksum, whatever the output format.
std::string canonical_plan_text(const session::Session& s);
std::string plan_checksum(const session::Session& s);
// FNV-1a, 64 bit.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace mortar::robot_program
