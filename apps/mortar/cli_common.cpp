#include "cli_common.hpp"

#include <iostream>

#include "mortar/scene/scene_io.hpp"

namespace mortar::app {

std::optional<scene::Scene> load_scene_or_report(const std::string& path, bool show_progress) {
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
  return std::move(*scene);
}

}  // namespace mortar::app
