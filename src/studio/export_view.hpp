#pragma once
// The robot program of a session's approved plan, for the page: the formats the scene's robot
// takes, the preflight's findings before a download, and the download itself — the one file, or
// the program's files in one ZIP archive. Made by the export module (mortar::robot_program),
// exactly as `mortar export --session FILE` makes them.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/export/export.hpp"
#include "mortar/session/session.hpp"

namespace mortar::studio::internal {

// The formats a program for the scene's robot can be written in.
std::vector<robot_program::Format> export_formats(const scene::Scene& scene);

// The format asked for (?format=F); kUsage naming the formats that fit when it is missing, unknown
// or not one the robot takes.
Expected<robot_program::Format> export_format(const scene::Scene& scene, const std::string& text);

// {"format", "approved", "ok", "findings": [{"severity", "message"}], "download"}: what the
// preflight says about exporting the current plan, and the name the download will have.
nlohmann::json preflight_view(const session::Session& session, robot_program::Format format,
                              const std::string& session_file);

struct Download {
  std::string name;          // "brick_wall.zip", "brick_wall.json"
  std::string content_type;  // "application/zip", …
  std::string bytes;
};

// The program as one download. Fails as robot_program::generate() does (not approved: kRejected;
// the preflight's errors: kInfeasible).
Expected<Download> program_download(const session::Session& session, robot_program::Format format,
                                    const std::string& session_file);

}  // namespace mortar::studio::internal
