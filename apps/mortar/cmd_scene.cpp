// mortar scene check: validate scene files and say what is in them.
// mortar scene from-ifc: a building model as the target structure a scene carries.
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli_common.hpp"
#include "commands.hpp"
#include "mortar/ifc/ifc.hpp"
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
    if (const auto& t = scene->target_structure()) {
      std::cout << "  target structure: " << t->elements.size() << " elements in " << scene::courses_of(*t).size()
                << " courses" << (t->source.empty() ? "" : " from " + t->source) << "\n";
    }
  }
  return exit;
}

struct FromIfcOptions {
  std::string model;
  std::string out;
};

// What was read, in words, on standard error: the counts by type, and every element not mapped.
void tell_model(const std::string& file, const scene::TargetStructure& t) {
  std::map<std::string, int> by_type;
  for (const auto& e : t.elements) ++by_type[e.ifc_type];
  std::string kinds;
  for (const auto& [type, n] : by_type) kinds += (kinds.empty() ? "" : ", ") + std::to_string(n) + " " + type;
  std::cerr << file << ": " << t.elements.size() << " elements" << (kinds.empty() ? "" : " (" + kinds + ")") << " in "
            << scene::courses_of(t).size() << " courses; lengths in " << t.length_unit << "\n";
  for (const auto& u : t.unmapped) {
    std::cerr << file << ":" << u.id << " " << u.ifc_type << ": not mapped: " << u.reason << "\n";
  }
}

int run_from_ifc(const FromIfcOptions& o) {
  Diagnostics diag;
  auto t = ifc::read_ifc_file(o.model, diag);
  if (!t) {
    for (const auto& line : diag.lines(o.model)) std::cerr << line << "\n";
    std::cerr << o.model << ": the building model was not read (" << diag.size() << " problem"
              << (diag.size() == 1 ? "" : "s") << ")\n";
    return kExitBadInput;
  }
  tell_model(o.model, *t);
  const std::string text = nlohmann::json{{"target_structure", scene::target_structure_to_json(*t)}}.dump(2) + "\n";
  if (o.out.empty()) {
    std::cout << text;
    return kExitOk;
  }
  std::ofstream f(o.out, std::ios::binary);
  if (!(f << text) || !f.flush()) {
    std::cerr << o.out << ": could not be written\n";
    return kExitUsage;
  }
  std::cerr << "Wrote " << o.out << "\n";
  return kExitOk;
}

}  // namespace

Action add_scene_command(CLI::App& app) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto from_ifc_options = std::make_shared<FromIfcOptions>();
  CLI::App* cmd = app.add_subcommand("scene", "Work with scene files");
  cmd->require_subcommand(1);
  CLI::App* check = cmd->add_subcommand("check", "Validate scene files; list every problem with its field");
  check->footer("\nExit status: 0 every file is valid, 3 a file has problems (each printed as\n"
                "file:field: what is wrong), 2 usage error.");
  check->add_option("files", *files, "Scene files (JSON)")->required();
  CLI::App* from_ifc = cmd->add_subcommand("from-ifc", "Read a building model (IFC) as the target structure a scene carries");
  from_ifc->footer(
      "\nReads walls and their parts (IfcWall, IfcWallStandardCase with IfcBuildingElementPart by\n"
      "aggregation), IfcMember, IfcBeam and IfcBuildingElementProxy, each as an upright box: its\n"
      "placement (local placements composed) and size (an extruded rectangle or a bounding box),\n"
      "converted from the model's length unit to metres. Prints {\"target_structure\": …}, a\n"
      "fragment to put in a scene file (docs/SCENE.md); a scene may instead name the file with\n"
      "\"building_model\": \"MODEL.ifc\". Elements that are not such boxes are listed on standard\n"
      "error by id and type with the reason, and under \"unmapped\".\n\n"
      "Exit status: 0 read, 3 the file has errors (each naming the entity, #id and type), 2 usage error.\n\n"
      "Example:\n  mortar scene from-ifc wall.ifc --out wall_target.json");
  from_ifc->add_option("model", from_ifc_options->model, "The IFC file (STEP, .ifc)")->required()->check(CLI::ExistingFile);
  from_ifc->add_option("--out", from_ifc_options->out, "Write the JSON to this file instead of standard output");
  return [files, check, from_ifc_options, from_ifc]() -> int {
    if (check->parsed()) return run_check(*files);
    if (from_ifc->parsed()) return run_from_ifc(*from_ifc_options);
    return kExitUsage;
  };
}

}  // namespace mortar::app
