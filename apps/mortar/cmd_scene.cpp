// mortar scene check: validate scene files and say what is in them.
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mortar/robot/kinematics.hpp"

namespace mortar::app {

namespace {

int run_check(const std::vector<std::string>& files) {
  int exit = kExitOk;
  for (const auto& f : files) {
    auto scene = load_scene_or_report(f, /*show_progress=*/true);
    if (!scene) {
      exit = kExitBadInput;
      continue;
    }
    std::cout << f << ": ok — \"" << scene->name() << "\", " << scene->objects().size()
              << " objects, robot " << scene->robot().model << "\n";
    for (const auto& o : scene->objects()) {
      const std::string& on = scene->support_of(o.name);
      std::cout << "  " << o.name << " (" << o.type << ")" << (on.empty() ? "" : " on " + on) << "\n";
    }
  }
  return exit;
}

}  // namespace

Action add_scene_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("scene", "Work with scene files");
  cmd->require_subcommand(1);
  CLI::App* check = cmd->add_subcommand("check", "Validate scene files; list every problem with its field");
  check->footer("\nExit status: 0 every file is valid, 3 a file has problems (each printed as\n"
                "file:field: what is wrong), 2 usage error.");
  check->add_option("files", *files, "Scene files (JSON)")->required();
  return [files, check] { return check->parsed() ? run_check(*files) : kExitUsage; };
}

}  // namespace mortar::app
