// `mortar scene check` of a scene with 100,000 objects (issue 10, point 5): it is valid, every
// support is found, and progress is shown. The check must be near linear; CTest's TIMEOUT for
// this test (tests/cli/CMakeLists.txt, generous) is the only bound — nothing here measures time.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace mortar {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

TEST(SceneScale, AHundredThousandObjectsAreCheckedWithProgress) {
  constexpr int kSide = 316;  // 316 x 316 bricks + 1 table = 99,857 objects
  constexpr double kPitch = 0.15, kTable = 48.0;
  json objects = json::array();
  objects.push_back({{"name", "Slab"}, {"type", "table"}, {"size", {kTable, kTable, 0.75}},
                     {"pose", {{"xyz", {30.0, 0.0, 0.375}}, {"rpy_deg", {0, 0, 0}}}}});
  for (int i = 0; i < kSide; ++i) {
    for (int k = 0; k < kSide; ++k) {
      json o = {{"name", "b_" + std::to_string(i) + "_" + std::to_string(k)},
                {"type", "brick"},
                {"size", {0.1, 0.1, 0.05}},
                {"pose", {{"xyz", {30.0 - kTable / 2 + 0.2 + i * kPitch, -kTable / 2 + 0.2 + k * kPitch, 0.775}}}}};
      if ((i + k) % 2 == 0) o["on"] = "Slab";  // the others are found from geometry
      objects.push_back(std::move(o));
    }
  }
  const json scene = {{"name", "yard"},
                      {"robot", {{"model", "kuka_kr60_3"}, {"base", {{"xyz", {0, 0, 0}}}}, {"tool", {{"xyz", {0, 0, 0.2}}}}}},
                      {"objects", objects}};
  const fs::path path = fs::temp_directory_path() / ("mortar_scale_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << scene.dump();
  const auto r = testing::run({"scene", "check", path.string()});
  fs::remove(path);
  EXPECT_EQ(r.exit_code, 0) << r.err.substr(0, 2000);
  EXPECT_NE(r.out.find("99857 objects"), std::string::npos) << r.out.substr(0, 300);
  EXPECT_NE(r.out.find("b_315_315 (brick) on Slab"), std::string::npos);
  EXPECT_NE(r.out.find("b_0_1 (brick) on Slab"), std::string::npos);  // found from geometry
  EXPECT_NE(r.err.find("checking"), std::string::npos) << "no progress shown: " << r.err.substr(0, 300);
}

}  // namespace
}  // namespace mortar
