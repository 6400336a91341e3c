#pragma once
// The target structure: what a building model says should stand, as boxes (docs/SCENE.md,
// "The building model"). The IFC reader (mortar::ifc) makes it from a model file; a scene
// carries it inline as "target_structure", so sessions and the planner need no IFC library.
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/diagnostics.hpp"
#include "mortar/core/pose.hpp"

namespace mortar::scene {

// One element of the model as a box standing upright: its own z is vertical.
struct TargetElement {
  std::string id;        // the model's id for it: "#23" for an IFC entity
  std::string ifc_type;  // IfcBuildingElementPart, IfcBeam, IfcMember, IfcWall, …
  std::string name;      // the element's own name or object type ("" when it has none)
  std::string part_of;   // id of the wall it is a part of ("" when none)
  Vec3 size = Vec3::Zero();     // [m] full extents along its own x, y, z
  Pose X_MO = Pose::Identity(); // [m] the box centre in the model's frame, turned about z only
};

// An element the reader found and could not turn into a box, with the reason in words.
struct UnmappedElement {
  std::string id;
  std::string ifc_type;
  std::string reason;  // "its body is an IfcFacetedBrep, not an extruded rectangle or a bounding box"
};

struct TargetStructure {
  std::string source;             // the model file it was read from (as named)
  std::string length_unit;        // the model's length unit ("MILLIMETRE", "METRE", "INCH", …)
  double metres_per_unit = 1.0;   // what one model length unit is in metres
  std::vector<TargetElement> elements;  // in the model's order
  std::vector<UnmappedElement> unmapped;
};

// The courses of the structure: element indices grouped by the height of their bottom (within
// `tolerance` [m]), lowest first, each course in the model's order.
std::vector<std::vector<std::size_t>> courses_of(const TargetStructure& t, double tolerance = 0.005);

// {"source", "length_unit", "metres_per_unit", "elements": [{"id", "ifc_type", "name",
// "part_of", "size", "pose"}], "unmapped": [{"id", "ifc_type", "reason"}]} — lengths in metres.
nlohmann::json target_structure_to_json(const TargetStructure& t);
// Reads that form; every problem goes to `diag` under `path` and nullopt is returned.
std::optional<TargetStructure> parse_target_structure(const nlohmann::json& j, const std::string& path,
                                                      Diagnostics& diag);

}  // namespace mortar::scene
