#pragma once
// Shared set-up for the export tests: the paper's two scenarios as approved sessions, built from
// their primitive programs directly (Session::apply), so no test depends on the interpreter.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mortar/export/export.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"
#include "../support/scenes.hpp"

namespace mortar::robot_program::testing {

inline constexpr const char* kWallProgram =
    R"([{"op":"WALL","source":"Table_1","target":"Table_2","object_type":"brick","layers":3,"per_layer":3}])";
inline constexpr const char* kBeamsProgram =
    R"([{"op":"LINEAR","source":"Stack_1","target":"Assembly_Table","object_type":"beam","count":5,)"
    R"("spacing":"even","orientation":"parallel","start":"left_edge"}])";

struct Scenario {
  const char* name;        // golden file stem
  const char* scene_file;  // relative to the source tree, recorded in the headers
  const char* program;
  const char* said;
};

inline const Scenario kWall{"brick_wall", "examples/scenes/brick_wall.json", kWallProgram,
                            "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer."};
inline const Scenario kWallAbb{"brick_wall_abb", "examples/scenes/brick_wall_abb.json", kWallProgram, kWall.said};
inline const Scenario kWallUr{"brick_wall_ur10e", "examples/scenes/brick_wall_ur10e.json", kWallProgram, kWall.said};
inline const Scenario kBeams{"timber_beams", "examples/scenes/timber_beams.json", kBeamsProgram,
                             "Place 5 beams from Stack 1 evenly spaced and parallel on the assembly table, "
                             "starting from the left edge."};

// The scenario's session with its plan applied (and approved when asked).
inline session::Session make_session(const Scenario& sc, bool approve = true) {
  session::Session s(mortar::testing::load_scene(sc.scene_file));
  const session::Turn& t = s.apply(nlohmann::json::parse(sc.program), sc.said, "test");
  EXPECT_EQ(t.status, session::Status::kOk) << t.message;
  if (approve) {
    EXPECT_TRUE(s.approve().has_value());
  }
  return s;
}

// Golden files: tests/data/golden/export/<file>; MORTAR_UPDATE_GOLDEN=1 rewrites them.
inline const std::string kGoldenDir = std::string(MORTAR_SOURCE_DIR) + "/tests/data/golden/export";

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool update_golden() {
  const char* env = std::getenv("MORTAR_UPDATE_GOLDEN");
  return env != nullptr && *env != '\0' && std::string(env) != "0";
}

inline Program make_program(const Scenario& sc, Format f) {
  const session::Session s = make_session(sc);
  Settings st;
  st.sample_period = 0.5;  // [s] coarse trajectory samples keep the golden files small
  auto p = generate(s, f, st, Provenance{sc.scene_file, ""});
  EXPECT_TRUE(p) << (p ? "" : p.error().message());
  return p ? std::move(*p) : Program{};
}

inline void check_golden(const Scenario& sc, Format f) {
  const Program p = make_program(sc, f);
  ASSERT_FALSE(p.files.empty());
  for (const File& file : p.files) {
    const std::string path = kGoldenDir + "/" + file.name;
    if (update_golden()) {
      std::filesystem::create_directories(kGoldenDir);
      std::ofstream(path, std::ios::binary) << file.text;
      continue;
    }
    ASSERT_TRUE(std::filesystem::exists(path)) << path << " is missing; run with MORTAR_UPDATE_GOLDEN=1";
    const std::string golden = read_text(path);
    if (file.text == golden) continue;
    // Name the first line that differs instead of printing whole files.
    std::istringstream a(file.text), b(golden);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
      if (!ga || !gb || la != lb) break;
    }
    ADD_FAILURE() << file.name << " differs from its golden file at line " << line << ":\n  now:    " << la
                  << "\n  golden: " << lb << "\n(run with MORTAR_UPDATE_GOLDEN=1 if the change is intended)";
  }
}

}  // namespace mortar::robot_program::testing
