#pragma once
// Recognising a standing structure (a wall, a tower, a row) from any one of its objects, in
// the scene as the plan so far leaves it: which objects belong, its courses, the direction it
// runs, its pitch, joint and bond. CONTINUE builds on it; QUERY reads it.
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/primitives/primitives.hpp"
#include "mortar/scene/scene.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

struct Structure {
  enum class Kind { kWall, kTower, kRow };
  Kind kind = Kind::kWall;
  std::string support;  // the table it stands on
  std::string type;     // its objects' kind
  std::vector<std::vector<std::string>> courses;  // bottom first; each in order along its run
  primitives::Along along = primitives::Along::kLeftRight;
  double pitch = 0.0;        // [m] centre to centre along the run
  double course_height = 0.0;  // [m]
  double bond_shift = 0.0;   // [m] the second course's start minus the first's, along the run
  double yaw = 0.0;          // objects' heading on the support
  double u0 = 0.0, v0 = 0.0; // first course's first centre: along, across (support frame)
  double bottom = 0.0;       // first course's bottom above the support's top [m]
  Vec3 size = Vec3::Zero();  // one object's extents
  int task = -1;             // the plan's task that built it, or -1 when it stands in the scene
  std::vector<double> top_u; // along-run centres of the top course (support frame), in order

  // The along-run centres a course short of the first lacks (a wall left half built), from its
  // own bond: empty when the top course is whole or the structure is no wall of two courses.
  std::vector<double> top_gaps() const;

  int layers() const { return static_cast<int>(courses.size()); }
  int per_layer() const { return courses.empty() ? 0 : static_cast<int>(courses.front().size()); }
  int count() const;
  std::vector<std::string> members() const;
  std::string noun() const { return kind == Kind::kWall ? "wall" : kind == Kind::kTower ? "tower" : "row"; }
};

// The structure `name` belongs to. Fails with a sentence when `name` is not part of one.
Expected<Structure> recognise(const Layout& layout, const scene::Scene& scene, const std::string& name);

}  // namespace mortar::plan::internal
