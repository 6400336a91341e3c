// Hostile scene files through `mortar scene check` (issue 10, points 4, 5 and 8): numbers that
// do not fit a double, absurd poses and sizes, quaternions that are not unit, what JSON readers
// disagree on (a BOM, a NUL byte, a key given twice), and where a broken file breaks (line and
// column). Reference: CONTRACT §3 and §5 (exit 3, one "file:field: what is wrong" line each).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace mortar {
namespace {

using nlohmann::json;
using testing::run;
namespace fs = std::filesystem;

const std::string kWall = std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/brick_wall.json";

json wall() {
  std::ifstream in(kWall);
  return json::parse(in);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("mortar_hostile_scene_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// `scene check` of the brick wall with `edit` applied; 12345.5 in the dump becomes `number`.
testing::CommandResult check_edited(const std::string& name, const std::function<void(json&)>& edit,
                                    const std::string& number = "") {
  json j = wall();
  edit(j);
  std::string text = j.dump(2);
  if (!number.empty()) {
    const auto at = text.find("12345.5");
    EXPECT_NE(at, std::string::npos);
    text.replace(at, 7, number);
  }
  const std::string path = write_temp(name, text);
  auto r = run({"scene", "check", path});
  fs::remove(path);
  return r;
}

void expect_refused(const testing::CommandResult& r, const std::string& field_and_words) {
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_NE(r.err.find(field_and_words), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("internal"), std::string::npos) << r.err;
}

TEST(HostileScene, ANumberTooLargeForADoubleIsABadFileWithItsPlace) {
  const auto r = check_edited("overflow.json", [](json& j) { j["objects"][1]["pose"]["xyz"][0] = 12345.5; }, "1e309");
  expect_refused(r, "number too large");
  EXPECT_NE(r.err.find("line "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("column "), std::string::npos) << r.err;
}

TEST(HostileScene, EveryNumberHasASaneRangeAndTheFieldIsNamed) {
  expect_refused(check_edited("base_far.json", [](json& j) { j["robot"]["base"]["xyz"][0] = 1e300; }),
                 "robot.base.xyz[0]");
  expect_refused(check_edited("base_yaw.json", [](json& j) { j["robot"]["base"]["rpy_deg"][2] = 1e308; }),
                 "robot.base.rpy_deg[2]");
  expect_refused(check_edited("object_yaw.json", [](json& j) { j["objects"][2]["pose"]["rpy_deg"][2] = 1e308; }),
                 "objects[2].pose.rpy_deg[2]");
  expect_refused(check_edited("tool_long.json", [](json& j) { j["robot"]["tool"]["xyz"][2] = 1e6; }),
                 "robot.tool.xyz[2]");
  expect_refused(check_edited("quat_huge.json",
                              [](json& j) {
                                j["robot"]["base"].erase("rpy_deg");
                                j["robot"]["base"]["quat_wxyz"] = {1e300, 1e300, 1e300, 1e300};
                              }),
                 "robot.base.quat_wxyz: ");
  expect_refused(check_edited("quat_short.json",
                              [](json& j) {
                                j["objects"][0]["pose"].erase("rpy_deg");
                                j["objects"][0]["pose"]["quat_wxyz"] = {0.5, 0, 0, 0};
                              }),
                 "objects[0].pose.quat_wxyz: ");
  expect_refused(check_edited("mass.json", [](json& j) { j["objects"][1]["mass"] = 1e12; }), "objects[1].mass");
  // A unit quaternion to four decimals is fine.
  const auto ok = check_edited("quat_ok.json", [](json& j) {
    j["objects"][0]["pose"].erase("rpy_deg");
    j["objects"][0]["pose"]["quat_wxyz"] = {0.7071, 0, 0, 0.7071};
  });
  EXPECT_EQ(ok.err.find("quat_wxyz"), std::string::npos) << ok.err;
}

TEST(HostileScene, ByteOrderMarkNulAndRepeatedKeysAreRefused) {
  const std::string text = wall().dump(2);
  const std::string bom = write_temp("bom.json", "\xEF\xBB\xBF" + text);
  expect_refused(run({"scene", "check", bom}), "byte order mark");
  std::string with_nul = text;
  with_nul.insert(with_nul.rfind('}'), std::string("\0 {\"x\": 1}", 10));
  const std::string nul = write_temp("nul.json", with_nul);
  expect_refused(run({"scene", "check", nul}), "NUL byte at line");
  std::string twice = text;
  twice.insert(twice.find("\"name\""), "\"name\": \"first\",\n  ");
  const std::string dup = write_temp("dup.json", twice);
  expect_refused(run({"scene", "check", dup}), "twice");
  for (const auto& p : {bom, nul, dup}) fs::remove(p);
}

TEST(HostileScene, BrokenJsonSaysLineAndColumn) {
  const std::string path = write_temp("broken.json", "{\n  \"name\": \"x\",\n  \"robot\": [1, 2,, 3]\n}\n");
  const auto r = run({"scene", "check", path});
  expect_refused(r, "line 3, column 18");
  fs::remove(path);
}

TEST(HostileScene, NotUtf8InsideAStringIsRefusedWithItsPlace) {
  const std::string path = write_temp("latin1.json", "{\"name\": \"Mauer f\xFCr Tisch\", \"objects\": []}");
  const auto r = run({"scene", "check", path});
  expect_refused(r, "UTF-8");
  EXPECT_NE(r.err.find("line 1, column 18"), std::string::npos) << r.err;
  fs::remove(path);
}

}  // namespace
}  // namespace mortar
