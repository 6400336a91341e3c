#pragma once
// Reading and writing scene files. Every problem is collected with its field path
// (`objects[3].size`) before the file is rejected whole.
#include <functional>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "mortar/core/diagnostics.hpp"
#include "mortar/core/expected.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::scene {

// Told how loading a scene goes, for long work: the stage ("reading objects", "checking
// supports and overlaps", "finding supports"), how many objects are done, and how many in all.
using LoadProgress = std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

// Parses and validates a scene; on failure every problem is in `diag` and nullopt returned.
// A relative `mesh` path is read from `folder` (load_scene_file: the scene file's folder; empty:
// the working directory).
std::optional<Scene> parse_scene(const nlohmann::json& j, Diagnostics& diag, const LoadProgress& progress = {},
                                 const std::string& folder = {});
// Reads a scene file; the error message lists every problem, one per line, "file:field: …".
Expected<Scene> load_scene_file(const std::string& path, Diagnostics& diag, const LoadProgress& progress = {});

// The scene as a file holds it; an object's `mesh` is written as its resolved, absolute path.
nlohmann::json scene_to_json(const Scene& scene);

}  // namespace mortar::scene
