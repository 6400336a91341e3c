// The building-model path as a user runs it: `mortar scene from-ifc` on models written by
// IfcPlusPlus's writer (a wall of 9 bricks, a row of 5 beams), a broken model named by entity,
// and one command from an IFC file to an approved plan and a KRL program with the paper's
// brick-wall supply — with the user's overrides in words — and the model's wall standing in the
// MuJoCo physics check, every brick within 3 mm and 0.5° of its plan.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "../ifc/ifc_models.hpp"
#include "run_command.hpp"

namespace mortar::testing {
namespace {

using nlohmann::json;

const std::string kBrickScene = std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/brick_wall.json";
const std::string kBuild = "Build the wall from the model on Table 2";

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mortar_ifc_cli_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// The paper's brick-wall scene beside `wall.ifc`, naming it as its building model.
std::string scene_with_model(const std::filesystem::path& dir, const std::string& ifc_text) {
  write(dir / "wall.ifc", ifc_text);
  std::ifstream in(kBrickScene);
  json scene = json::parse(in);
  scene["building_model"] = "wall.ifc";
  return write(dir / "scene.json", scene.dump(2));
}

std::vector<json> plan_lines(const CommandResult& r) {
  std::vector<json> out;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty()) out.push_back(json::parse(line));
  }
  return out;
}

TEST(IfcCli, FromIfcWritesTheNineBricksAndListsTheDoor) {
  const auto dir = fresh_dir("from_ifc");
  const auto file = write(dir / "wall.ifc", brick_wall_ifc(3, 3, 0.0, true, true));
  const auto r = run({"scene", "from-ifc", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  const json& t = j.at("target_structure");
  ASSERT_EQ(t.at("elements").size(), 9u);
  EXPECT_EQ(t.at("length_unit"), "MILLIMETRE");
  for (const auto& e : t["elements"]) {
    EXPECT_EQ(e["ifc_type"], "IfcBuildingElementPart");
    EXPECT_NEAR(e["size"][0].get<double>(), 0.215, 1e-9);
  }
  ASSERT_EQ(t.at("unmapped").size(), 1u);
  EXPECT_EQ(t["unmapped"][0]["ifc_type"], "IfcDoor");
  EXPECT_TRUE(std::regex_search(r.err, std::regex("wall\\.ifc:#[0-9]+ IfcDoor: not mapped: mortar builds walls"))) << r.err;
  EXPECT_NE(r.err.find("9 elements (9 IfcBuildingElementPart) in 3 courses; lengths in MILLIMETRE"), std::string::npos) << r.err;
}

TEST(IfcCli, FromIfcReadsARowOfFiveBeams) {
  const auto dir = fresh_dir("beams");
  const auto file = write(dir / "beams.ifc", beam_row_ifc(5));
  const auto out = (dir / "target.json").string();
  const auto r = run({"scene", "from-ifc", file, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(out);
  const json t = json::parse(in).at("target_structure");
  ASSERT_EQ(t.at("elements").size(), 5u);
  for (const auto& e : t["elements"]) {
    EXPECT_EQ(e["ifc_type"], "IfcBeam");
    EXPECT_NEAR(e["size"][0].get<double>(), 0.9, 1e-9);
    EXPECT_NEAR(e["size"][2].get<double>(), 0.038, 1e-9);
  }
}

TEST(IfcCli, ABrokenModelIsRefusedNamingTheEntity) {
  const auto dir = fresh_dir("broken");
  std::string text = brick_wall_ifc(1, 1);
  text = std::regex_replace(text, std::regex("IFCLOCALPLACEMENT\\(\\$,(#[0-9]+)\\)"), "IFCLOCALPLACEMENT($,#9999)",
                            std::regex_constants::format_first_only);
  const auto file = write(dir / "broken.ifc", text);
  const auto r = run({"scene", "from-ifc", file});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(std::regex_search(r.err, std::regex("broken\\.ifc:#[0-9]+ IFCLOCALPLACEMENT: refers to #9999, which the "
                                                  "file does not define")))
      << r.err;
  // A scene naming it is refused too, naming the model's problem.
  write(dir / "wall.ifc", text);
  std::ifstream in(kBrickScene);
  json scene = json::parse(in);
  scene["building_model"] = "wall.ifc";
  const auto sr = run({"scene", "check", write(dir / "scene.json", scene.dump())});
  EXPECT_EQ(sr.exit_code, 3);
  EXPECT_NE(sr.err.find("IFCLOCALPLACEMENT: refers to #9999"), std::string::npos) << sr.err;
}

TEST(IfcCli, HelpSaysWhatIsReadAndWhatComesOut) {
  const auto r = run({"scene", "from-ifc", "--help"});
  EXPECT_EQ(r.exit_code, 0);
  for (const char* words : {"IfcBuildingElementPart", "IfcBeam", "IfcMember", "IfcBuildingElementProxy",
                            "target_structure", "building_model", "unmapped"}) {
    EXPECT_NE(r.out.find(words), std::string::npos) << words;
  }
}

TEST(IfcCli, OneCommandFromTheModelToAnApprovedKrlProgram) {
  const auto dir = fresh_dir("krl");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  const auto out = dir / "out";
  const auto r = run({"export", "--scene", scene, "--say", kBuild, "--approve", "--format", "krl", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(out / "scene.src"));
  EXPECT_TRUE(std::filesystem::exists(out / "scene.dat"));
  // The same from the example scene with --model: the IFC file named on the command line.
  const auto out2 = dir / "out2";
  const auto r2 = run({"export", "--scene", kBrickScene, "--model", (dir / "wall.ifc").string(), "--say", kBuild,
                       "--approve", "--format", "krl", "--out", out2.string()});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  EXPECT_TRUE(std::filesystem::exists(out2 / "brick_wall.src"));
}

TEST(IfcCli, TheModelIsPlannedBottomCourseFirstWithMatchingBricks) {
  const auto dir = fresh_dir("plan");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  const auto r = run({"plan", "--scene", scene, "--say", kBuild, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto turns = plan_lines(r);
  ASSERT_EQ(turns.size(), 1u);
  const json& t = turns[0];
  EXPECT_EQ(t["status"], "ok") << t["message"];
  EXPECT_EQ(t["primitives"][0]["op"], "BUILD_MODEL");
  ASSERT_EQ(t["placements"].size(), 9u);
  EXPECT_EQ(t["motions"].size(), 54u);
  double z = 0.0;
  for (const auto& p : t["placements"]) {
    const double pz = p["to"]["xyz"][2].get<double>();
    EXPECT_GE(pz, z - 1e-9) << "a course above was placed before one below";
    z = pz;
  }
  // Three courses of 65 mm on Table_2's top (0.75 m): centres at 0.7825, 0.8475, 0.9125.
  EXPECT_NEAR(t["placements"][0]["to"]["xyz"][2].get<double>(), 0.7825, 1e-6);
  EXPECT_NEAR(t["placements"][8]["to"]["xyz"][2].get<double>(), 0.9125, 1e-6);
}

// The model's wall stands in MuJoCo as the WALL with the same placements does, by either way of
// naming the model. Its bricks touch head to head (0 mm joints), where MuJoCo 2.2.2's box-box
// collider made phantom contacts 0.2 m deep: 2 of 9 stood (src/sim/box_contacts.hpp).
TEST(IfcCli, TheModelsWallStandsInThePhysicsCheck) {
  const auto dir = fresh_dir("simulate");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  const std::vector<std::vector<std::string>> runs = {
      {"plan", "--scene", scene, "--say", kBuild, "--simulate", "--json"},
      {"plan", "--scene", kBrickScene, "--model", (dir / "wall.ifc").string(), "--say", kBuild, "--simulate", "--json"}};
  for (const auto& args : runs) {
    SCOPED_TRACE(args[2]);
    const auto r = run(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const auto turns = plan_lines(r);
    ASSERT_EQ(turns.size(), 1u);
    const json& t = turns[0];
    ASSERT_EQ(t["status"], "ok") << t["message"];
    EXPECT_EQ(t["primitives"][0]["op"], "BUILD_MODEL");
    const json& sim = t.at("simulation");
    EXPECT_TRUE(sim["ok"].get<bool>()) << sim["message"];
    ASSERT_EQ(sim["objects"].size(), 9u);
    for (const auto& o : sim["objects"]) {
      EXPECT_EQ(o["verdict"], "stands") << o["object"] << ": " << sim["message"];
      EXPECT_LT(o["position_error_m"].get<double>(), 0.003) << o["object"];
      EXPECT_LT(o["angle_error_deg"].get<double>(), 0.5) << o["object"];
    }
  }
}

TEST(IfcCli, TheUserOverridesTheModelInWords) {
  const auto dir = fresh_dir("override");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  const auto plain = plan_lines(run({"plan", "--scene", scene, "--say", kBuild, "--json"}));
  const auto r = run({"plan", "--scene", scene, "--say", kBuild + ", but only the first two courses and 10 cm further back",
                      "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto turns = plan_lines(r);
  ASSERT_EQ(turns.size(), 1u);
  const json& t = turns[0];
  ASSERT_EQ(t["status"], "ok") << t["message"];
  EXPECT_EQ(t["primitives"][0]["courses"], 2);
  ASSERT_EQ(t["placements"].size(), 6u);
  // "10 cm back" is toward the front edge (−y of Table_2), as "move it back" is.
  ASSERT_EQ(plain.size(), 1u);
  const double y0 = plain[0]["placements"][0]["to"]["xyz"][1].get<double>();
  EXPECT_NEAR(t["placements"][0]["to"]["xyz"][1].get<double>(), y0 - 0.10, 1e-6);
  // As a follow-up turn the same words change the model just planned.
  const auto follow = plan_lines(run({"plan", "--scene", scene, "--say", kBuild, "--say", "only the first course",
                                      "--json"}));
  ASSERT_EQ(follow.size(), 2u);
  EXPECT_EQ(follow[1]["status"], "ok") << follow[1]["message"];
  EXPECT_EQ(follow[1]["placements"].size(), 3u);
}

// Sentences written for this test before the interpreter read them: other ways to ask for the
// model, its courses and a shift, and the paper's own sentence, which still means a WALL.
TEST(IfcCli, OtherWaysToAskForTheModel) {
  const auto dir = fresh_dir("phrasing");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  struct Case {
    std::string say, op;
    int courses;  // 0: not said
    std::string shift;
  };
  const std::vector<Case> cases = {
      {"Lay the bricks for the IFC model onto table two", "BUILD_MODEL", 0, ""},
      {"put up the building model on Table 2, just the bottom course", "BUILD_MODEL", 1, ""},
      {"build our model on table 2 5 cm to the left", "BUILD_MODEL", 0, "left"},
      {"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.", "WALL", 0, ""},
  };
  for (const auto& c : cases) {
    const auto turns = plan_lines(run({"plan", "--scene", scene, "--say", c.say, "--json"}));
    ASSERT_EQ(turns.size(), 1u) << c.say;
    const json& t = turns[0];
    EXPECT_EQ(t["status"], "ok") << c.say << ": " << t["message"];
    ASSERT_FALSE(t["primitives"].empty()) << c.say;
    const json& p = t["primitives"][0];
    EXPECT_EQ(p["op"], c.op) << c.say;
    if (c.op != "BUILD_MODEL") continue;
    EXPECT_EQ(p["target"], "Table_2") << c.say;
    EXPECT_EQ(p.value("courses", 0), c.courses) << c.say;
    if (!c.shift.empty()) {
      ASSERT_TRUE(p.contains("shifts")) << c.say;
      EXPECT_EQ(p["shifts"][0]["direction"], c.shift) << c.say;
    } else {
      EXPECT_FALSE(p.contains("shifts")) << c.say;
    }
  }
}

TEST(IfcCli, TooManyCoursesOrNoModelAreToldInWords) {
  const auto dir = fresh_dir("refusals");
  const auto scene = scene_with_model(dir, brick_wall_ifc(3, 3));
  auto turns = plan_lines(run({"plan", "--scene", scene, "--say", kBuild + ", only the first 5 courses", "--json"}));
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_EQ(turns[0]["status"], "infeasible");
  EXPECT_NE(turns[0]["message"].get<std::string>().find("has only 3 courses"), std::string::npos) << turns[0]["message"];
  turns = plan_lines(run({"plan", "--scene", kBrickScene, "--say", kBuild, "--json"}));
  ASSERT_EQ(turns.size(), 1u);
  EXPECT_NE(turns[0]["status"], "ok");
  EXPECT_NE(turns[0]["message"].get<std::string>().find("no building model"), std::string::npos) << turns[0]["message"];
}

}  // namespace
}  // namespace mortar::testing
