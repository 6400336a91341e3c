// Verifies scene loading against CONTRACT §3: the shipped scenes load and are consistent, a
// bad file is rejected with every problem listed by field, and a scene survives a round trip.
#include "mortar/scene/scene_io.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "../support/meshes.hpp"

namespace mortar::scene {
namespace {

const std::string kDir = std::string(MORTAR_SOURCE_DIR);

Scene load_ok(const std::string& rel) {
  Diagnostics d;
  auto s = load_scene_file(kDir + "/" + rel, d);
  EXPECT_TRUE(s.has_value()) << d.joined();
  return s ? std::move(*s) : Scene{};
}

TEST(SceneIo, BrickWallSceneHasNineBricksOnTable1) {
  const Scene s = load_ok("examples/scenes/brick_wall.json");
  EXPECT_EQ(s.robot().model, "kuka_kr60_3");
  int bricks = 0;
  for (const auto& o : s.objects()) {
    if (o.type == "brick") {
      ++bricks;
      EXPECT_EQ(s.support_of(o.name), "Table_1");
    }
  }
  EXPECT_EQ(bricks, 9);
  ASSERT_NE(s.find("Table_2"), nullptr);
  EXPECT_NEAR(s.robot().X_FT.translation().z(), 0.20, 1e-12);
}

TEST(SceneIo, TimberBeamsArePiledOnStack1) {
  const Scene s = load_ok("examples/scenes/timber_beams.json");
  EXPECT_EQ(s.support_of("beam_1"), "Stack_1");
  EXPECT_EQ(s.support_of("beam_5"), "beam_4");
  EXPECT_TRUE(s.rests_on("beam_5", "Stack_1"));
  EXPECT_FALSE(s.rests_on("beam_1", "Assembly_Table"));
  EXPECT_EQ(s.supported_by("beam_2"), std::vector<std::string>{"beam_3"});
}

TEST(SceneIo, SupportFoundFromGeometryWithoutOn) {
  const auto j = nlohmann::json::parse(R"({
    "robot": {"model": "kuka_kr60_3", "base": {"xyz": [0, 0, 0]}, "tool": {"xyz": [0, 0, 0.2]}},
    "objects": [
      {"name": "T", "type": "table", "size": [1, 1, 0.7], "pose": {"xyz": [1, 0, 0.35]}},
      {"name": "b", "type": "block", "size": [0.1, 0.1, 0.1], "pose": {"xyz": [1, 0, 0.75]}}]})");
  Diagnostics d;
  auto s = parse_scene(j, d);
  ASSERT_TRUE(s) << d.joined();
  EXPECT_EQ(s->support_of("b"), "T");
  EXPECT_EQ(s->support_of("T"), "");
}

TEST(SceneIo, RejectsAFileWithEveryProblemListed) {
  Diagnostics d;
  auto s = load_scene_file(kDir + "/tests/data/malformed_many.json", d);
  ASSERT_FALSE(s);
  const std::string all = d.joined();
  for (const char* want : {
           "robot.model: \"abb_irb120\" is not a robot mortar knows",
           "robot.base.xyz: must be a list of 3 numbers",
           "objects[0].size[1]: is -1.2 m; a size must be at least 1 mm",
           "objects[3].size[0]: is 215 m, more than 50 m: sizes are in metres",
           "objects[3].pos: is not an object field",
       }) {
    EXPECT_NE(all.find(want), std::string::npos) << "missing: " << want << "\n in: " << all;
  }
  EXPECT_GE(d.size(), 5u);
  // The message names the file, so a user knows which one.
  EXPECT_NE(s.error().message().find("malformed_many.json:robot.model"), std::string::npos);
}

TEST(SceneIo, TheGripperIsReadCheckedAndWrittenBackWhenItIsNotTheDefault) {
  const auto scene_with = [](const std::string& gripper) {
    return nlohmann::json::parse(R"({"robot": {"model": "kuka_kr60_3", "base": {"xyz": [0, 0, 0]},
      "tool": {"xyz": [0, 0, 0.2]}, "gripper": )" + gripper + R"(}, "objects": [
      {"name": "T", "type": "table", "size": [1, 1, 0.7], "pose": {"xyz": [1, 0, 0.35]}}]})");
  };
  Diagnostics d;
  auto s = parse_scene(scene_with(R"({"max_opening": 0.04, "clearance": 0.005})"), d);
  ASSERT_TRUE(s) << d.joined();
  EXPECT_DOUBLE_EQ(s->robot().gripper.max_opening, 0.04);
  EXPECT_DOUBLE_EQ(s->robot().gripper.clearance, 0.005);
  EXPECT_DOUBLE_EQ(s->robot().gripper.jaw_thickness, robot::GripperDescription{}.jaw_thickness) << "left out: the default";
  const auto j = scene_to_json(*s);
  EXPECT_DOUBLE_EQ(j["robot"]["gripper"]["max_opening"].get<double>(), 0.04);
  Diagnostics again;
  auto back = parse_scene(j, again);
  ASSERT_TRUE(back) << again.joined();
  EXPECT_DOUBLE_EQ(back->robot().gripper.clearance, 0.005);
  // The default gripper is not written: the paper's scenes read back as they were.
  EXPECT_FALSE(scene_to_json(load_ok("examples/scenes/brick_wall.json"))["robot"].contains("gripper"));

  Diagnostics bad;
  EXPECT_FALSE(parse_scene(scene_with(R"({"max_opening": 65, "jaws": 2, "clearance": "1 cm"})"), bad));
  const std::string all = bad.joined();
  for (const char* want : {"robot.gripper.max_opening: must be a number of metres, more than 0 and at most 0.5",
                           "robot.gripper.jaws: is not a gripper field",
                           "robot.gripper.clearance: must be a number of metres, 0 or more and at most 0.1"}) {
    EXPECT_NE(all.find(want), std::string::npos) << "missing: " << want << "\n in: " << all;
  }
}

TEST(SceneIo, RelationsAreCheckedWhenObjectsAreReadable) {
  const auto j = nlohmann::json::parse(R"({
    "robot": {"model": "kuka_kr60_3", "base": {"xyz": [0, 0, 0]}, "tool": {"xyz": [0, 0, 0.2]}},
    "objects": [
      {"name": "T", "type": "table", "size": [1, 1, 0.7], "pose": {"xyz": [1, 0, 0.35]}},
      {"name": "T", "type": "table", "size": [1, 1, 0.7], "pose": {"xyz": [3, 0, 0.35]}},
      {"name": "b", "type": "block", "size": [0.1, 0.1, 0.1], "pose": {"xyz": [1, 0, 0.75]}, "on": "Q"}]})");
  Diagnostics d;
  EXPECT_FALSE(parse_scene(j, d));
  const std::string all = d.joined();
  EXPECT_NE(all.find("objects[1].name: \"T\" is already the name of objects[0]"), std::string::npos) << all;
  EXPECT_NE(all.find("objects[2].on: \"Q\" is not the name of an object"), std::string::npos) << all;
}

TEST(SceneIo, FloatingAndOverlappingObjectsAreNamed) {
  Diagnostics d;
  EXPECT_FALSE(load_scene_file(kDir + "/tests/data/malformed_floating.json", d));
  const std::string all = d.joined();
  EXPECT_NE(all.find("objects[2].pose: \"brick_1\" is said to stand on \"Table_1\" but its bottom is"), std::string::npos) << all;
  EXPECT_NE(all.find("objects[1].pose: \"Table_2\" overlaps \"Table_1\""), std::string::npos) << all;
}

TEST(SceneIo, NotJsonSaysWhere) {
  Diagnostics d;
  auto s = load_scene_file(kDir + "/tests/data/malformed_not_json.json", d);
  ASSERT_FALSE(s);
  EXPECT_NE(d.joined().find("is not valid JSON at line 2, column 1: "), std::string::npos) << d.joined();
}

TEST(SceneIo, MissingFile) {
  Diagnostics d;
  auto s = load_scene_file(kDir + "/tests/data/there_is_no_such_file.json", d);
  ASSERT_FALSE(s);
  EXPECT_NE(d.joined().find("cannot open the file"), std::string::npos);
}

TEST(SceneIo, RoundTrip) {
  for (const char* f : {"examples/scenes/brick_wall.json", "examples/scenes/timber_beams.json"}) {
    const Scene a = load_ok(f);
    Diagnostics d;
    auto b = parse_scene(scene_to_json(a), d);
    ASSERT_TRUE(b) << d.joined();
    ASSERT_EQ(a.objects().size(), b->objects().size());
    for (std::size_t i = 0; i < a.objects().size(); ++i) {
      EXPECT_EQ(a.objects()[i].name, b->objects()[i].name);
      EXPECT_LT(position_error(a.objects()[i].X_WO, b->objects()[i].X_WO), 1e-9);
      EXPECT_LT(rotation_error(a.objects()[i].X_WO, b->objects()[i].X_WO), 1e-9);
      EXPECT_TRUE(a.objects()[i].size.isApprox(b->objects()[i].size));
      EXPECT_EQ(a.support_of(a.objects()[i].name), b->support_of(b->objects()[i].name));
    }
  }
}

// A scene file in its own folder whose third object names a mesh: an L of 0.4 × 0.3 × 0.1 m,
// written by the test to parts/l.stl, with the object's size `size`.
std::filesystem::path scene_with_mesh(const std::string& tag, const std::string& mesh, const std::string& size) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("mortar_scene_mesh_" + std::to_string(::getpid()) + "_" + tag);
  fs::create_directories(dir / "parts");
  mortar::testing::write_stl(dir / "parts" / "l.stl",
                             mortar::testing::triangles_of({{{0, 0, 0}, {0.4, 0.1, 0.1}}, {{0, 0.1, 0}, {0.1, 0.3, 0.1}}}));
  mortar::testing::write_text(dir / "scene.json", R"({
    "robot": {"model": "kuka_kr60_3", "base": {"xyz": [0, 0, 0]}, "tool": {"xyz": [0, 0, 0.2]}},
    "objects": [
      {"name": "T", "type": "table", "size": [1, 1, 0.7], "pose": {"xyz": [1, 0, 0.35]}},
      {"name": "b", "type": "block", "size": [0.1, 0.1, 0.1], "pose": {"xyz": [1.3, 0, 0.75]}},
      {"name": "bracket", "type": "fixture", "size": )" + size + R"(, "pose": {"xyz": [0.9, 0, 0.75]}, "mesh": ")" + mesh + R"("}]})");
  return dir;
}

TEST(SceneIo, AMeshIsReadFromTheScenesFolderAndWrittenBackResolved) {
  const auto dir = scene_with_mesh("ok", "parts/l.stl", "[0.4, 0.3, 0.1]");
  Diagnostics d;
  auto s = load_scene_file((dir / "scene.json").string(), d);
  ASSERT_TRUE(s) << d.joined();
  const Object* o = s->find("bracket");
  ASSERT_NE(o, nullptr);
  ASSERT_TRUE(o->mesh);
  EXPECT_EQ(o->mesh->triangles.size(), 24u);
  EXPECT_EQ(s->find("b")->mesh, nullptr) << "an object without a mesh is its box";
  EXPECT_TRUE(o->size.isApprox(Vec3(0.4, 0.3, 0.1))) << "the box still serves for grasp and placement";
  // Written back with the resolved path, the scene reads the same from any folder.
  const auto j = scene_to_json(*s);
  EXPECT_EQ(j["objects"][2]["mesh"], (dir / "parts" / "l.stl").string());
  Diagnostics again;
  auto back = parse_scene(j, again, {}, "/");
  ASSERT_TRUE(back) << again.joined();
  ASSERT_TRUE(back->find("bracket")->mesh);
  EXPECT_EQ(back->find("bracket")->mesh->vertices, o->mesh->vertices);
  std::filesystem::remove_all(dir);
}

TEST(SceneIo, AMeshThatIsMissingOrLargerThanItsBoxIsNamedWithItsObject) {
  const auto missing = scene_with_mesh("missing", "parts/gone.stl", "[0.4, 0.3, 0.1]");
  Diagnostics d;
  EXPECT_FALSE(load_scene_file((missing / "scene.json").string(), d));
  EXPECT_NE(d.joined().find("objects[2].mesh: the mesh file '" + (missing / "parts" / "gone.stl").string() + "' does not exist (object \"bracket\")"),
            std::string::npos) << d.joined();
  std::filesystem::remove_all(missing);

  const auto large = scene_with_mesh("large", "parts/l.stl", "[0.3, 0.3, 0.1]");
  Diagnostics d2;
  EXPECT_FALSE(load_scene_file((large / "scene.json").string(), d2));
  EXPECT_NE(d2.joined().find("objects[2].mesh: the mesh in 'parts/l.stl' is 0.4 × 0.3 × 0.1 m, larger than the object's size 0.3 × 0.3 × 0.1 m (object \"bracket\")"),
            std::string::npos) << d2.joined();
  std::filesystem::remove_all(large);

  const auto empty = scene_with_mesh("empty", "", "[0.4, 0.3, 0.1]");
  Diagnostics d3;
  EXPECT_FALSE(load_scene_file((empty / "scene.json").string(), d3));
  EXPECT_NE(d3.joined().find("objects[2].mesh: must be the name of an STL, OBJ or PLY file (object \"bracket\")"), std::string::npos) << d3.joined();
  std::filesystem::remove_all(empty);
}

}  // namespace
}  // namespace mortar::scene
