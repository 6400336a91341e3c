#pragma once
// Shared pieces of the mortar command-line subcommands.
#include <optional>
#include <string>

#include "mortar/scene/scene.hpp"

namespace CLI {
class App;
class Option;
}

namespace mortar::app {

// CONTRACT §5 exit codes, in one place.
enum Exit : int {
  kExitOk = 0,
  kExitInternal = 1,
  kExitUsage = 2,
  kExitBadInput = 3,
  kExitTurnFailed = 4,
};

// Loads a scene, printing every problem as "file:field: what is wrong" on standard error. With
// `show_progress`, a scene of many objects also tells its stages on standard error. The
// building model it names (or `model`, an IFC file that replaces it) becomes its target
// structure.
std::optional<scene::Scene> load_scene_or_report(const std::string& path, bool show_progress = false,
                                                 const std::string& model = "");

// --model FILE.ifc: the building model to build from, instead of the one the scene names.
CLI::Option* add_model_option(CLI::App* cmd, std::string& model);

// --speed PERCENT: the fraction of every axis's speed and acceleration the motion is timed with
// (and the exported program runs at), 1…100, default 30. A value outside gets a sentence saying
// what it must be.
CLI::Option* add_speed_option(CLI::App* cmd, double& percent);

}  // namespace mortar::app
