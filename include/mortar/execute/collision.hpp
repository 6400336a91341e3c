#pragma once
// The collision model of a cell (FCL): the robot's solids from robot::RobotGeometry, the
// object it carries, every scene object where it stands at the moment (supply, already placed),
// the floor and the scene's keep-out zones. A check also tests the arm against itself (the
// solid pairs robot::solid_pairs() leaves to check) and the carried object against the arm and
// the tool (all but the jaws holding it). Queries answer which robot part would hit what, in
// words a sentence can use.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/pose.hpp"
#include "mortar/robot/geometry.hpp"
#include "mortar/robot/kinematics.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::execute {

// What a query hit: the robot part ("the forearm", or the carried object's name) and the
// obstacle: a scene object's name, "the floor", "the keep-out zone NAME", or one of the robot's
// own parts ("the arm's forearm", "the gripper").
struct Contact {
  enum class Obstacle { kObject, kFloor, kZone, kRobot };
  std::string part;
  bool carried = false;  // the part is the carried object
  std::string what;      // how a sentence names the part: "the forearm", "the brick in the gripper"
  std::string obstacle;
  Obstacle kind = Obstacle::kObject;
  // The scene object's index (kObject), −1 for the floor, the zone's index (kZone), the robot
  // solid's index in RobotGeometry::solids() (kRobot).
  int obstacle_index = -1;
};

// "the wrist would hit the arm's forearm", "the brick in the gripper would hit brick_4",
// "the forearm would enter the keep-out zone fence".
std::string contact_words(const Contact& contact);
// What the user can do about it, a sentence with a leading space ("" when moving the obstacle is
// no remedy, as for the robot's own parts): " Move brick_4 out of the way, or change the
// arrangement."
std::string contact_advice(const Contact& contact);

// Contacts that are expected at a given moment: the gripper on the object it is about to grasp
// or has just released, the carried object on the support it leaves or lands on.
struct Allowed {
  std::vector<int> gripper;  // scene object indices the gripper may touch
  std::vector<int> carried;  // scene object indices the carried object may touch
};

class CollisionWorld {
 public:
  // Every scene object at its scene pose. Boxes shrink by `shrink` per face so that objects
  // that merely touch (a brick on a table, two bricks side by side) do not count as colliding.
  // `margin` pads the robot's solids and the carried object for checks in free space (see
  // check()).
  CollisionWorld(const scene::Scene& scene, const robot::RobotGeometry& geometry,
                 double shrink = kDefaultShrink, double margin = kDefaultMargin);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  static constexpr double kDefaultShrink = 0.001;  // [m]
  // Joint-space moves are checked with the robot and its load padded by this much, more than
  // half the largest travel of any point between two checked samples (≤ 1 cm TCP, ≤ 1° per
  // joint), so that nothing grazes an obstacle between samples either [m].
  static constexpr double kDefaultMargin = 0.01;
  // The largest turn of any joint between two checked samples, as the margin assumes [rad]. The
  // arm's own links are kept apart by half what this lets them travel relative to each other.
  static constexpr double kSampleAngle = deg_to_rad(1.0);

  // Moves scene object `index` to X_WO (it was placed there).
  void move_object(int index, const Pose& X_WO);
  // Attaches scene object `index` to the TCP with X_TO (object in the TCP frame); it leaves the
  // environment until detach() puts it back at its pose X_WO.
  void attach(int index, const Pose& X_TO);
  void detach(const Pose& X_WO);
  int carried() const { return carried_; }
  // Moves the gripper's jaws to `opening` (their inner faces' distance from the TCP axis, at
  // most the gripper's max_opening, where they start): every later check tests them there.
  void set_jaw_opening(double opening);
  double jaw_opening() const;

  // The first contact of the robot at configuration q (and of what it carries), or nullopt.
  // `padded`: with the free-space margin (for joint-space moves, away from any contact).
  std::optional<Contact> check(const robot::Joints& q, const Allowed& allowed = {}, bool padded = false) const;

  // Configurations checked so far.
  std::size_t checks() const { return checks_; }

  // Clearance bounds (on by default): a solid found farther than a bound from every obstacle's
  // box keeps that bound, and at later configurations where its own pose has moved by less
  // (translation plus rotation times its reach) it is clear without a query. The bound only
  // ever answers "clear" where the exact test would; everything else takes the exact test.
  // Any change of the cell (move_object, attach, detach) drops the bounds.
  void use_clearance_bounds(bool on);
  // Solid queries (robot solids and the carried object, against the cell) that a bound
  // answered, and that went to the exact test, so far.
  std::size_t bound_skips() const { return bound_skips_; }
  std::size_t exact_queries() const { return exact_queries_; }
  // Configurations a whole certificate answered (every query of them), so far.
  std::size_t certified() const { return certified_; }
  // Fresh solid bounds that came from the clearance map of the cell (not a probe), so far.
  std::size_t map_bounds() const;
  // Robot solid pairs the self-collision check tests (robot::solid_pairs() at the margin).
  std::size_t self_pairs() const;

  const scene::Scene& scene() const { return *scene_; }
  const robot::RobotGeometry& geometry() const { return *geometry_; }
  const Pose& base() const { return X_WB_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  const scene::Scene* scene_;
  const robot::RobotGeometry* geometry_;
  Pose X_WB_;
  int carried_ = -1;
  mutable std::size_t checks_ = 0;
  mutable std::size_t bound_skips_ = 0;
  mutable std::size_t exact_queries_ = 0;
  mutable std::size_t certified_ = 0;
};

}  // namespace mortar::execute
