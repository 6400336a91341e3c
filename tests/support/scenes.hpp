#pragma once
// The one scene loader of the tests: a scene file of the source tree, loaded through the
// product's reader; a scene that does not load fails the calling test with every problem listed.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "mortar/core/diagnostics.hpp"
#include "mortar/scene/scene_io.hpp"

namespace mortar::testing {

// `relative` to the source tree ("examples/scenes/brick_wall.json") as an absolute path.
inline std::string source_path(const std::string& relative) { return std::string(MORTAR_SOURCE_DIR) + "/" + relative; }

// The scene at `relative` (to the source tree); an empty scene, and a test failure, if it does not load.
inline scene::Scene load_scene(const std::string& relative) {
  Diagnostics d;
  auto s = scene::load_scene_file(source_path(relative), d);
  EXPECT_TRUE(s) << relative << ": " << d.joined();
  return s ? std::move(*s) : scene::Scene{};
}
// examples/scenes/<name>
inline scene::Scene load_example(const std::string& name) { return load_scene("examples/scenes/" + name); }
// tests/data/<name>
inline scene::Scene load_data(const std::string& name) { return load_scene("tests/data/" + name); }

// The scene a case table names ("scene": … in tests/data/*_cases.json), loaded once per test
// program: "yard" is tests/data/interpret_yard.json, "s1_…" to "s9_…" the development set's
// scenes copied into tests/data/scenes, any other name examples/scenes/<name>.json.
inline const scene::Scene& case_scene(const std::string& name) {
  static std::map<std::string, scene::Scene> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  const bool devset = name.size() > 2 && name[0] == 's' && name[2] == '_';
  const std::string path = name == "yard" ? "tests/data/interpret_yard.json"
                           : devset       ? "tests/data/scenes/" + name + ".json"
                                          : "examples/scenes/" + name + ".json";
  return cache.emplace(name, load_scene(path)).first->second;
}

}  // namespace mortar::testing
