#include "mortar/scene/scene_io.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "mortar/core/box_grid.hpp"
#include "mortar/core/json_file.hpp"
#include "field_readers.hpp"
#include "scene_ranges.hpp"
#include "zone_io.hpp"

namespace mortar::scene {

namespace {

using nlohmann::json;

constexpr double kRestTol = 0.005;         // [m] `on`: bottom within this of the support's top
constexpr double kOverlapShrink = 0.002;   // [m] interpenetration that is tolerated

// Objects from 1 mm to 50 m: a larger one is surely a unit mistake.
constexpr internal::SizeRule kObjectSize = {0.001, true, "a size must be at least 1 mm", 50.0,
                                            "more than 50 m: sizes are in metres, not millimetres"};

using internal::quote;
using internal::read_text;

// `robot.gripper` (optional): the parallel gripper's jaws, each number in metres within a range
// a gripper has (docs/SCENE.md); what it leaves out keeps the default.
void read_gripper(const json& g, Diagnostics& diag, robot::GripperDescription& out) {
  if (!g.is_object()) {
    diag.add("robot.gripper", "must be an object with jaw_thickness, jaw_width, max_opening and clearance (metres)");
    return;
  }
  struct Field {
    const char* key;
    double* value;
    double lo, hi;  // [m] lo exclusive, hi inclusive
  };
  const Field fields[] = {{"jaw_thickness", &out.jaw_thickness, 0.0, 0.2},
                          {"jaw_width", &out.jaw_width, 0.0, 0.5},
                          {"max_opening", &out.max_opening, 0.0, 0.5},
                          {"clearance", &out.clearance, -1e-12, 0.1}};
  for (const auto& [key, value] : g.items()) {
    const Field* f = nullptr;
    for (const Field& x : fields) f = key == x.key ? &x : f;
    const std::string path = "robot.gripper." + key;
    if (!f) {
      diag.add(path, "is not a gripper field (jaw_thickness, jaw_width, max_opening, clearance)");
    } else if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() <= f->lo ||
               value.get<double>() > f->hi) {
      char buf[120];
      std::snprintf(buf, sizeof buf, "must be a number of metres, %s and at most %g", f->lo < 0 ? "0 or more" : "more than 0",
                    f->hi);
      diag.add(path, buf);
    } else {
      *f->value = value.get<double>();
    }
  }
}

void read_robot(const json& j, Diagnostics& diag, RobotSetup& robot) {
  if (!j.contains("robot")) {
    diag.add("robot", "is missing (the robot model, its base pose and its tool)");
    return;
  }
  const json& r = j["robot"];
  if (!r.is_object()) {
    diag.add("robot", "must be an object with model, base and tool");
    return;
  }
  if (read_text(r, "model", "robot", diag, robot.model, true) && !mortar::robot::find_robot(robot.model)) {
    diag.add("robot.model", quote(robot.model) + " is not a robot mortar knows; use " + mortar::robot::known_robots_text());
  }
  if (r.contains("base")) {
    pose_from_json(r["base"], "robot.base", diag, robot.X_WB);
  } else {
    diag.add("robot.base", "is missing (the pose of the robot base in the world)");
  }
  if (r.contains("tool")) {
    pose_from_json(r["tool"], "robot.tool", diag, robot.X_FT);
  } else {
    diag.add("robot.tool", "is missing (the tool centre point relative to the flange)");
  }
  if (r.contains("gripper")) read_gripper(r["gripper"], diag, robot.gripper);
  for (const auto& [key, value] : r.items()) {
    if (key != "model" && key != "base" && key != "tool" && key != "gripper") {
      diag.add("robot." + key, "is not a robot field (model, base, tool, gripper)");
    }
  }
}

const std::set<std::string> kObjectKeys = {"name", "type", "size", "pose", "on", "color",
                                           "colour", "material", "label", "mass", "mesh", "description"};

constexpr double kMeshFit = 0.001;  // [m] a mesh may stand out of its object's box by this much per side

std::string metres(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.3g × %.3g × %.3g m", v.x(), v.y(), v.z());
  return buf;
}

// `mesh`: the file (relative to `folder`, the scene file's), read, and inside the object's box.
void read_object_mesh(const json& o, const std::string& path, const std::string& folder, Diagnostics& diag, Object& obj) {
  if (!o.contains("mesh")) return;
  const std::string field = path + ".mesh";
  const std::string of = obj.name.empty() ? "" : " (object " + quote(obj.name) + ")";
  if (!o["mesh"].is_string() || o["mesh"].get<std::string>().empty()) {
    diag.add(field, "must be the name of an STL, OBJ or PLY file" + of);
    return;
  }
  std::filesystem::path file = std::filesystem::path(o["mesh"].get<std::string>());
  if (file.is_relative() && !folder.empty()) file = std::filesystem::path(folder) / file;
  auto mesh = read_mesh(file.string());
  if (!mesh) {
    diag.add(field, mesh.error().message() + of);
    return;
  }
  const Vec3 extent = mesh->hi() - mesh->lo();
  if ((extent.array() > obj.size.array() + 2 * kMeshFit).any()) {
    diag.add(field, "the mesh in '" + o["mesh"].get<std::string>() + "' is " + metres(extent) + ", larger than the object's size " +
                        metres(obj.size) + of + ": the mesh must fit inside the object's box, which grasping and placing use");
    return;
  }
  obj.mesh = std::make_shared<const Mesh>(std::move(*mesh));
}

std::optional<Object> read_object(const json& o, const std::string& path, const std::string& folder, Diagnostics& diag) {
  if (!o.is_object()) {
    diag.add(path, "must be an object with name, type, size and pose");
    return std::nullopt;
  }
  const std::size_t before = diag.size();
  Object obj;
  if (read_text(o, "name", path, diag, obj.name, true) && obj.name.empty()) {
    diag.add(path + ".name", "is empty");
  }
  if (read_text(o, "type", path, diag, obj.type, true) && obj.type.empty()) {
    diag.add(path + ".type", "is empty");
  }
  internal::read_size(o, path, kObjectSize, diag, obj.size);
  internal::read_centre_pose(o, path, "the object's", diag, obj.X_WO);
  read_text(o, "on", path, diag, obj.on, false);
  if (!read_text(o, "color", path, diag, obj.color, false)) {
    read_text(o, "colour", path, diag, obj.color, false);
  }
  read_text(o, "material", path, diag, obj.material, false);
  read_text(o, "label", path, diag, obj.label, false);
  if (o.contains("mass")) {
    if (!o["mass"].is_number() || !(o["mass"].get<double>() > 0.0) ||
        !std::isfinite(o["mass"].get<double>())) {
      diag.add(path + ".mass", "must be a positive number of kilograms");
    } else {
      obj.mass = o["mass"].get<double>();
    }
  }
  if (diag.size() == before) read_object_mesh(o, path, folder, diag, obj);
  for (const auto& [key, value] : o.items()) {
    if (!kObjectKeys.count(key)) {
      diag.add(path + "." + key,
               "is not an object field (name, type, size, pose, on, color, material, label, mass, mesh)");
    }
  }
  if (diag.size() != before) return std::nullopt;
  return obj;
}

// Relations between objects: unique names, `on` naming a real support underneath, no
// interpenetration.
void check_relations(const std::vector<Object>& objs, Diagnostics& diag) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const std::string path = "objects[" + std::to_string(i) + "]";
    auto [it, fresh] = index.emplace(objs[i].name, i);
    if (!fresh) {
      diag.add(path + ".name", quote(objs[i].name) + " is already the name of objects[" +
                                   std::to_string(it->second) + "]; names must be unique");
    }
  }
  for (std::size_t i = 0; i < objs.size(); ++i) {
    const Object& o = objs[i];
    const std::string path = "objects[" + std::to_string(i) + "]";
    if (o.on.empty()) continue;
    auto it = index.find(o.on);
    if (it == index.end()) {
      diag.add(path + ".on", quote(o.on) + " is not the name of an object in this scene");
      continue;
    }
    if (it->second == i) {
      diag.add(path + ".on", quote(o.name) + " cannot stand on itself");
      continue;
    }
    const Box b = o.box(), s = objs[it->second].box();
    const double gap = b.bottom_z() - s.top_z();
    if (std::abs(gap) > kRestTol) {
      std::ostringstream m;
      m.precision(3);
      m << quote(o.name) << " is said to stand on " << quote(o.on) << " but its bottom is "
        << std::fixed << std::abs(gap) << " m " << (gap > 0 ? "above" : "below") << " its top ("
        << s.top_z() << " m); set pose.xyz z to " << s.top_z() + b.centre().z() - b.bottom_z();
      diag.add(path + ".pose", m.str());
    } else if (!footprints_overlap(b, s)) {
      diag.add(path + ".pose", quote(o.name) + " is said to stand on " + quote(o.on) +
                                   " but is not above it");
    }
  }
  // `on` must not form a loop: every chain of supports is walked once (a tower of 100,000
  // objects stays linear); an object whose chain never ends is reported.
  const std::size_t n = objs.size();
  std::vector<int> state(n, 0);  // 0 not seen, 1 on the current walk, 2 done
  std::vector<bool> endless(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::size_t> walk;
    std::size_t cur = i;
    bool loop = false;
    while (true) {
      if (state[cur] == 1) {
        loop = true;
        break;
      }
      if (state[cur] == 2) {
        loop = endless[cur];
        break;
      }
      state[cur] = 1;
      walk.push_back(cur);
      const auto it = objs[cur].on.empty() ? index.end() : index.find(objs[cur].on);
      if (it == index.end()) break;
      cur = it->second;
    }
    for (std::size_t k : walk) {
      state[k] = 2;
      endless[k] = loop;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (endless[i]) {
      diag.add("objects[" + std::to_string(i) + "].on",
               "the `on` relations starting at " + quote(objs[i].name) + " form a loop");
    }
  }
  // Overlaps: only boxes near each other are compared.
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (const Object& o : objs) boxes.push_back(o.box());
  const BoxGrid grid(boxes);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k : grid.near(i)) {
      if (k <= i) continue;
      if (boxes_overlap(boxes[i], boxes[k], kOverlapShrink)) {
        diag.add("objects[" + std::to_string(k) + "].pose",
                 quote(objs[k].name) + " overlaps " + quote(objs[i].name) +
                     " (objects[" + std::to_string(i) + "]); two solids cannot share space");
      }
    }
  }
}

}  // namespace

std::optional<Scene> parse_scene(const json& j, Diagnostics& diag, const LoadProgress& progress,
                                 const std::string& folder) {
  const auto tell = [&](std::string_view stage, std::size_t done, std::size_t total) {
    if (progress) progress(stage, done, total);
  };
  if (!j.is_object()) {
    diag.add("", "a scene must be a JSON object with name, robot and objects");
    return std::nullopt;
  }
  std::string name;
  if (j.contains("name") && !j["name"].is_string()) diag.add("name", "must be a text string");
  if (j.contains("name") && j["name"].is_string()) name = j["name"].get<std::string>();
  const bool in_range = internal::check_ranges(j, diag);
  RobotSetup robot;
  read_robot(j, diag, robot);
  std::vector<Object> objects;
  if (!j.contains("objects")) {
    diag.add("objects", "is missing (the list of tables, bricks, …)");
  } else if (!j["objects"].is_array()) {
    diag.add("objects", "must be a list of objects");
  } else {
    bool all_read = true;
    const std::size_t n = j["objects"].size();
    for (std::size_t i = 0; i < n; ++i) {
      if (i % 10000 == 0) tell("reading objects", i, n);
      auto o = read_object(j["objects"][i], "objects[" + std::to_string(i) + "]", folder, diag);
      if (o) objects.push_back(std::move(*o)); else all_read = false;
    }
    if (all_read && in_range) {
      tell("checking supports and overlaps", n, n);
      check_relations(objects, diag);
    }
  }
  std::vector<Zone> zones = internal::read_zones(j, diag);
  std::string building_model;
  if (j.contains("building_model") && (!j["building_model"].is_string() || j["building_model"].get<std::string>().empty())) {
    diag.add("building_model", "must be the name of an IFC file (relative to the scene file), e.g. \"wall.ifc\"");
  } else if (j.contains("building_model")) {
    building_model = j["building_model"].get<std::string>();
  }
  std::optional<TargetStructure> target;
  if (j.contains("target_structure")) target = parse_target_structure(j["target_structure"], "target_structure", diag);
  for (const auto& [key, value] : j.items()) {
    if (key != "name" && key != "robot" && key != "objects" && key != "zones" && key != "description" &&
        key != "building_model" && key != "target_structure") {
      diag.add(key, "is not a scene field (name, robot, objects, zones, building_model, target_structure)");
    }
  }
  if (!diag.empty()) return std::nullopt;
  tell("finding supports", objects.size(), objects.size());
  Scene scene(std::move(name), std::move(robot), std::move(objects), std::move(zones));
  scene.set_building_model(std::move(building_model));
  if (target) scene.set_target_structure(std::move(*target));
  return scene;
}

Expected<Scene> load_scene_file(const std::string& path, Diagnostics& diag, const LoadProgress& progress) {
  auto j = read_json_file(path, diag);
  if (!j) return Error(ErrorCode::kBadInput, diag.joined(path));
  auto scene = parse_scene(*j, diag, progress, std::filesystem::path(path).parent_path().string());
  if (!scene) return Error(ErrorCode::kBadInput, diag.joined(path));
  // A building model is named relative to the scene file, as a person keeps them side by side.
  if (!scene->building_model().empty()) {
    const std::filesystem::path model(scene->building_model());
    if (model.is_relative()) scene->set_building_model((std::filesystem::path(path).parent_path() / model).string());
  }
  return std::move(*scene);
}

json scene_to_json(const Scene& scene) {
  json objs = json::array();
  for (const Object& o : scene.objects()) {
    json jo = {{"name", o.name}, {"type", o.type}, {"size", {o.size.x(), o.size.y(), o.size.z()}},
               {"pose", pose_to_json(o.X_WO)}};
    if (!o.on.empty()) jo["on"] = o.on;
    if (!o.color.empty()) jo["color"] = o.color;
    if (!o.material.empty()) jo["material"] = o.material;
    if (!o.label.empty()) jo["label"] = o.label;
    if (o.mass) jo["mass"] = *o.mass;
    if (o.mesh) jo["mesh"] = o.mesh->file;  // resolved: the scene reads back from any folder
    objs.push_back(std::move(jo));
  }
  json out = {{"name", scene.name()},
              {"robot",
               {{"model", scene.robot().model},
                {"base", pose_to_json(scene.robot().X_WB)},
                {"tool", pose_to_json(scene.robot().X_FT)}}},
              {"objects", std::move(objs)}};
  // Optional: absent when the gripper is the default one.
  const robot::GripperDescription& g = scene.robot().gripper;
  const robot::GripperDescription d;
  if (g.jaw_thickness != d.jaw_thickness || g.jaw_width != d.jaw_width || g.max_opening != d.max_opening ||
      g.clearance != d.clearance) {
    out["robot"]["gripper"] = {{"jaw_thickness", g.jaw_thickness}, {"jaw_width", g.jaw_width},
                               {"max_opening", g.max_opening}, {"clearance", g.clearance}};
  }
  if (!scene.zones().empty()) out["zones"] = internal::zones_to_json(scene.zones());  // optional: absent when none
  // The target structure inline (not the model file): a saved session needs no IFC reader.
  if (scene.target_structure()) out["target_structure"] = target_structure_to_json(*scene.target_structure());
  return out;
}

}  // namespace mortar::scene
