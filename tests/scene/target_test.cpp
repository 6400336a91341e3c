// Verifies the scene's building model fields (docs/SCENE.md): "target_structure" inline is read,
// checked field by field and written back; "building_model" is resolved against the scene
// file's folder; the courses of a structure are its elements grouped by the height of their bottom.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::scene {
namespace {

using nlohmann::json;

json brick_scene_json() {
  std::ifstream in(mortar::testing::source_path("examples/scenes/brick_wall.json"));
  return json::parse(in);
}

json element(const std::string& id, double z) {
  return {{"id", id}, {"ifc_type", "IfcBuildingElementPart"}, {"size", {0.215, 0.1025, 0.065}},
          {"pose", {{"xyz", {0.0, 0.0, z}}, {"rpy_deg", {0, 0, 90}}}}};
}

TEST(TargetStructure, InlineIsReadAndWrittenBack) {
  json j = brick_scene_json();
  j["target_structure"] = {{"source", "wall.ifc"}, {"length_unit", "MILLIMETRE"}, {"metres_per_unit", 0.001},
                           {"elements", {element("#1", 0.0325), element("#2", 0.0975), element("#3", 0.0327)}},
                           {"unmapped", {{{"id", "#9"}, {"ifc_type", "IfcDoor"}, {"reason", "a door"}}}}};
  Diagnostics d;
  auto s = parse_scene(j, d);
  ASSERT_TRUE(s) << d.joined();
  ASSERT_TRUE(s->target_structure());
  const auto& t = *s->target_structure();
  EXPECT_EQ(t.elements.size(), 3u);
  EXPECT_EQ(t.unmapped.size(), 1u);
  EXPECT_NEAR(yaw_of(t.elements[0].X_MO.linear()), kPi / 2, 1e-9);
  // #1 and #3 share a course (bottoms 0.2 mm apart), #2 is the next.
  const auto courses = courses_of(t);
  ASSERT_EQ(courses.size(), 2u);
  EXPECT_EQ(courses[0], (std::vector<std::size_t>{0, 2}));
  EXPECT_EQ(courses[1], (std::vector<std::size_t>{1}));
  Diagnostics again;
  auto back = parse_scene(scene_to_json(*s), again);
  ASSERT_TRUE(back) << again.joined();
  ASSERT_TRUE(back->target_structure());
  EXPECT_EQ(back->target_structure()->elements.size(), 3u);
  EXPECT_EQ(back->target_structure()->source, "wall.ifc");
}

TEST(TargetStructure, EveryProblemIsNamedByItsField) {
  json j = brick_scene_json();
  json bad = element("#1", 0.0325);
  bad["size"] = {0.215, -1, 0.065};
  json tilted = element("#2", 0.1);
  tilted["pose"]["rpy_deg"] = {10, 0, 0};
  j["target_structure"] = {{"elements", {bad, tilted, {{"id", "#3"}}}}, {"colour", "red"}};
  j["building_model"] = 5;
  Diagnostics d;
  EXPECT_FALSE(parse_scene(j, d));
  const std::string all = d.joined();
  for (const char* field : {"target_structure.elements[0].size", "target_structure.elements[1].pose: must be turned about the vertical only",
                            "target_structure.elements[2].ifc_type", "target_structure.elements[2].pose",
                            "target_structure.colour: is not a target structure field", "building_model: must be the name of an IFC file"}) {
    EXPECT_NE(all.find(field), std::string::npos) << field << " in: " << all;
  }
}

TEST(TargetStructure, ABuildingModelIsFoundBesideTheSceneFile) {
  const auto dir = std::filesystem::temp_directory_path() / "mortar_target_io_test";
  std::filesystem::create_directories(dir);
  json j = brick_scene_json();
  j["building_model"] = "models/wall.ifc";
  std::ofstream(dir / "scene.json") << j.dump();
  Diagnostics d;
  auto s = load_scene_file((dir / "scene.json").string(), d);
  ASSERT_TRUE(s) << d.joined();
  EXPECT_EQ(s->building_model(), (dir / "models/wall.ifc").string());
  EXPECT_FALSE(s->target_structure());  // read by mortar::ifc, not by the scene reader
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mortar::scene
