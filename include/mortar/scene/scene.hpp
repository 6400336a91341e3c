#pragma once
// The scene (CONTRACT §3): the robot's set-up and every object, with who stands on whom, and
// the zones of the cell (docs/SCENE.md).
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mortar/core/box.hpp"
#include "mortar/core/expected.hpp"
#include "mortar/core/pose.hpp"
#include "mortar/robot/geometry.hpp"
#include "mortar/robot/registry.hpp"
#include "mortar/scene/target.hpp"
#include "mortar/scene/mesh.hpp"
#include "mortar/scene/zone.hpp"

namespace mortar::scene {

struct Object {
  std::string name;
  std::string type;      // free word: table, brick, beam, block, stack, pallet, …
  Vec3 size = Vec3::Zero();  // [m] full extents along its own x, y, z
  Pose X_WO = Pose::Identity();
  std::string on;        // the supporting object's name ("" when on the floor)
  std::string color;
  std::string material;
  std::string label;
  std::optional<double> mass;  // [kg]
  // Its shape when it is not its box (`mesh` in the file): collision and drawing use these
  // triangles, which lie inside the box; grasp, placement, supports and physics use the box.
  std::shared_ptr<const Mesh> mesh;

  Box box() const { return Box{X_WO, size}; }
  Box box_at(const Pose& X_W) const { return Box{X_W, size}; }
};

struct RobotSetup {
  std::string model = "kuka_kr60_3";  // a name the robot registry knows
  Pose X_WB = Pose::Identity();  // robot base in the world
  Pose X_FT = Pose::Identity();  // tool centre point in the flange frame
  robot::GripperDescription gripper;  // the parallel gripper's jaws (docs/SCENE.md)
};

class Scene {
 public:
  Scene() = default;
  Scene(std::string name, RobotSetup robot, std::vector<Object> objects, std::vector<Zone> zones = {});

  const std::string& name() const { return name_; }
  const RobotSetup& robot() const { return robot_; }
  // The robot `robot().model` names, from the registry: every module takes the arm from here.
  // A Scene is only made with a known model (the loader checks; the constructor throws).
  const robot::RobotModel& robot_model() const {
    return robot_model_ ? *robot_model_ : mortar::robot::robot_model(robot_.model);
  }
  const std::vector<Object>& objects() const { return objects_; }
  const std::vector<Zone>& zones() const { return zones_; }
  // The named zone, or nullptr.
  const Zone* find_zone(std::string_view name) const;

  const Object* find(std::string_view name) const;
  // Index of the named object, or −1.
  int index_of(std::string_view name) const;
  // Name of the object `name` stands on ("" for the floor): the file's `on`, or geometry.
  const std::string& support_of(std::string_view name) const;
  // Supports from the nearest down to the floor (brick → pallet → table).
  std::vector<std::string> support_chain(std::string_view name) const;
  // True when `name` stands on `support`, directly or through others.
  bool rests_on(std::string_view name, std::string_view support) const;
  // Objects standing directly on `name`.
  std::vector<std::string> supported_by(std::string_view name) const;

  // The building model the scene names ("building_model", resolved against the scene file's
  // folder; "" when none) and the target structure read from it or given inline.
  const std::string& building_model() const { return building_model_; }
  void set_building_model(std::string path) { building_model_ = std::move(path); }
  const std::optional<TargetStructure>& target_structure() const { return target_; }
  void set_target_structure(TargetStructure t) { target_ = std::move(t); }

 private:
  void resolve_supports();

  std::string name_;
  RobotSetup robot_;
  const robot::RobotModel* robot_model_ = nullptr;
  std::vector<Object> objects_;
  std::vector<Zone> zones_;
  std::vector<std::string> support_;  // resolved support per object
  std::unordered_map<std::string, int> index_;  // name → position in objects_
  std::string building_model_;
  std::optional<TargetStructure> target_;
};

}  // namespace mortar::scene
