#include "cli_common.hpp"

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <iostream>

#include "mortar/ifc/ifc.hpp"
#include "mortar/scene/scene_io.hpp"

namespace mortar::app {

std::optional<scene::Scene> load_scene_or_report(const std::string& path, bool show_progress, const std::string& model) {
  constexpr std::size_t kManyObjects = 10000;  // below this, loading takes well under a second
  Diagnostics diag;
  std::string last_stage;
  const auto progress = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (total < kManyObjects) return;
    if (stage == last_stage && done % 50000 != 0) return;
    last_stage = std::string(stage);
    std::cerr << path << ": " << stage << " (" << done << " of " << total << " objects)…" << std::endl;
  };
  auto scene = scene::load_scene_file(path, diag, show_progress ? scene::LoadProgress(progress) : scene::LoadProgress());
  if (!scene) {
    for (const auto& line : diag.lines(path)) std::cerr << line << "\n";
    std::cerr << path << ": the scene was not loaded (" << diag.size() << " problem"
              << (diag.size() == 1 ? "" : "s") << ")\n";
    return std::nullopt;
  }
  // The building model the scene names becomes its target structure (mortar::ifc).
  if (!model.empty()) scene->set_building_model(model);
  if (Diagnostics model_diag; !ifc::attach_building_model(*scene, model_diag)) {
    for (const auto& line : model_diag.lines(scene->building_model())) std::cerr << line << "\n";
    std::cerr << path << ": the scene was not loaded: its building_model " << scene->building_model()
              << " could not be read\n";
    return std::nullopt;
  }
  return std::move(*scene);
}

CLI::Option* add_model_option(CLI::App* cmd, std::string& model) {
  return cmd->add_option("--model", model,
                         "A building model (IFC file) to build from, in place of the scene's building_model: "
                         "say \"build the wall from the model on Table 2\"")
      ->check(CLI::ExistingFile);
}

CLI::Option* add_speed_option(CLI::App* cmd, double& percent) {
  return cmd
      ->add_option("--speed", percent,
                   "Speed in % of every axis's maximum speed and acceleration, 1-100 (default 30)")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            char* end = nullptr;
            const double v = std::strtod(text.c_str(), &end);
            if (end == text.c_str() || *end != '\0' || !std::isfinite(v) || v < 1.0 || v > 100.0) {
              return "must be a percentage of the robot's axis speeds from 1 to 100 (30 is the default), not '" +
                     text + "'";
            }
            return "";
          },
          "PERCENT 1-100"));
}

}  // namespace mortar::app
