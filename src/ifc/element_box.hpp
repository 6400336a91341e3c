#pragma once
// An IFC product's placement and box, in metres: local placements composed up their chain,
// and the box from its body (an extruded rectangle) or its bounding box. Data errors (a
// missing point, a zero direction) go to the diagnostics under the entity; shapes that are
// not boxes are a reason in words, for the list of unmapped elements.
#include <memory>
#include <optional>
#include <string>

#include "mortar/core/diagnostics.hpp"
#include "mortar/core/pose.hpp"

class IfcProduct;

namespace mortar::ifc::internal {

// A box in the model frame: centre pose (any rotation) and full extents along its axes [m].
struct ModelBox {
  Pose X_MB = Pose::Identity();
  Vec3 size = Vec3::Zero();
};

// Either the box, or why the product is not one (`reason` set, box empty). Data errors go to
// `diag` and leave both empty. `metres_per_unit` scales every length of the model.
struct BoxResult {
  std::optional<ModelBox> box;
  std::string reason;
};
BoxResult product_box(const std::shared_ptr<IfcProduct>& product, double metres_per_unit, Diagnostics& diag);

// The box turned so its own z is vertical (its axes relabelled; boxes are symmetric), the pose
// turned about z only; nullopt when no axis is within `max_tilt` [rad] of vertical.
std::optional<ModelBox> upright(const ModelBox& b, double max_tilt);

}  // namespace mortar::ifc::internal
