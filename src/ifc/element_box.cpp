#include "element_box.hpp"

#include <cmath>

#include <ifcpp/IFC4/include/IfcAxis2Placement2D.h>
#include <ifcpp/IFC4/include/IfcAxis2Placement3D.h>
#include <ifcpp/IFC4/include/IfcBoundingBox.h>
#include <ifcpp/IFC4/include/IfcCartesianPoint.h>
#include <ifcpp/IFC4/include/IfcDirection.h>
#include <ifcpp/IFC4/include/IfcExtrudedAreaSolid.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcLocalPlacement.h>
#include <ifcpp/IFC4/include/IfcPositiveLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcProduct.h>
#include <ifcpp/IFC4/include/IfcProductRepresentation.h>
#include <ifcpp/IFC4/include/IfcReal.h>
#include <ifcpp/IFC4/include/IfcRectangleHollowProfileDef.h>
#include <ifcpp/IFC4/include/IfcRectangleProfileDef.h>
#include <ifcpp/IFC4/include/IfcRepresentation.h>
#include <ifcpp/IFC4/include/IfcRepresentationItem.h>

#include "step_scan.hpp"

namespace mortar::ifc::internal {

namespace {

constexpr int kDeepestPlacement = 64;  // a chain of local placements deeper than this loops

std::string label(const BuildingEntity& e) { return entity_label(e.m_entity_id, e.className()); }

// Reads a point of 2 or 3 coordinates [m]; false (with a problem) when it is not one.
bool read_point(const shared_ptr<IfcCartesianPoint>& p, const BuildingEntity& owner, const char* what, double scale,
                Diagnostics& diag, Vec3& out) {
  if (!p) {
    diag.add(label(owner), std::string("its ") + what + " is missing or is not an IfcCartesianPoint");
    return false;
  }
  const auto& c = p->m_Coordinates;
  if (c.size() < 2 || c.size() > 3) {
    diag.add(label(*p), "has " + std::to_string(c.size()) + " coordinates; a point has 2 or 3");
    return false;
  }
  out = Vec3::Zero();
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c[k] || !std::isfinite(c[k]->m_value)) {
      diag.add(label(*p), "coordinate " + std::to_string(k + 1) + " is not a number");
      return false;
    }
    out[static_cast<int>(k)] = c[k]->m_value * scale;
  }
  return true;
}

// Reads a direction (unit vector), or `fallback` when absent; false (with a problem) when zero.
bool read_direction(const shared_ptr<IfcDirection>& d, const Vec3& fallback, Diagnostics& diag, Vec3& out) {
  if (!d) {
    out = fallback;
    return true;
  }
  const auto& r = d->m_DirectionRatios;
  Vec3 v = Vec3::Zero();
  if (r.size() < 2 || r.size() > 3) {
    diag.add(label(*d), "has " + std::to_string(r.size()) + " direction ratios; a direction has 2 or 3");
    return false;
  }
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (!r[k] || !std::isfinite(r[k]->m_value)) {
      diag.add(label(*d), "direction ratio " + std::to_string(k + 1) + " is not a number");
      return false;
    }
    v[static_cast<int>(k)] = r[k]->m_value;
  }
  if (v.norm() < 1e-12) {
    diag.add(label(*d), "is a zero vector; a direction needs a length");
    return false;
  }
  out = v.normalized();
  return true;
}

// The frame of an IfcAxis2Placement3D: origin, z = Axis, x = RefDirection made square to z.
std::optional<Pose> axis_placement(const IfcAxis2Placement3D& a, double scale, Diagnostics& diag) {
  Vec3 p, z, x;
  if (!read_point(a.m_Location, a, "Location", scale, diag, p)) return std::nullopt;
  if (!read_direction(a.m_Axis, Vec3::UnitZ(), diag, z)) return std::nullopt;
  if (!read_direction(a.m_RefDirection, Vec3::UnitX(), diag, x)) return std::nullopt;
  x = x - x.dot(z) * z;
  if (x.norm() < 1e-9) {
    diag.add(label(a), "its RefDirection is parallel to its Axis: the placement has no x axis");
    return std::nullopt;
  }
  x.normalize();
  Mat3 R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return make_pose(p, R);
}

std::optional<Pose> axis_placement_2d(const IfcAxis2Placement2D& a, double scale, Diagnostics& diag) {
  Vec3 p, x;
  if (!read_point(a.m_Location, a, "Location", scale, diag, p)) return std::nullopt;
  if (!read_direction(a.m_RefDirection, Vec3::UnitX(), diag, x)) return std::nullopt;
  return make_pose(Vec3(p.x(), p.y(), 0.0), rot_z(std::atan2(x.y(), x.x())));
}

// X_M (pose in the model) of an object placement, its local placements composed.
BoxResult placement_of(const shared_ptr<IfcObjectPlacement>& placement, double scale, Diagnostics& diag, Pose& X_M) {
  X_M = Pose::Identity();
  shared_ptr<IfcObjectPlacement> cur = placement;
  for (int depth = 0; cur; ++depth) {
    if (depth > kDeepestPlacement) {
      diag.add(label(*placement), "its chain of PlacementRelTo does not end (it loops)");
      return {};
    }
    const auto local = dynamic_pointer_cast<IfcLocalPlacement>(cur);
    if (!local) return {std::nullopt, "it is placed by an " + std::string(cur->className()) + ", not by local placements"};
    const auto a3 = dynamic_pointer_cast<IfcAxis2Placement3D>(local->m_RelativePlacement);
    std::optional<Pose> X;
    if (a3) {
      X = axis_placement(*a3, scale, diag);
    } else if (const auto a2 = dynamic_pointer_cast<IfcAxis2Placement2D>(local->m_RelativePlacement)) {
      X = axis_placement_2d(*a2, scale, diag);
    } else {
      diag.add(label(*local), "its RelativePlacement is missing or is not an IfcAxis2Placement3D");
      return {};
    }
    if (!X) return {};
    X_M = *X * X_M;
    cur = local->m_PlacementRelTo;
  }
  return {ModelBox{}, ""};
}

// The box of an extruded rectangle in its product's frame.
BoxResult extruded_box(const IfcExtrudedAreaSolid& s, double scale, Diagnostics& diag) {
  const auto rect = dynamic_pointer_cast<IfcRectangleProfileDef>(s.m_SweptArea);
  if (!rect) {
    const std::string kind = s.m_SweptArea ? s.m_SweptArea->className() : "no profile";
    return {std::nullopt, "its body is extruded from " + kind + ", not from a rectangle"};
  }
  if (dynamic_pointer_cast<IfcRectangleHollowProfileDef>(s.m_SweptArea)) {
    return {std::nullopt, "its body is a hollow rectangle, not a solid box"};
  }
  if (!rect->m_XDim || !rect->m_YDim || !(rect->m_XDim->m_value > 0) || !(rect->m_YDim->m_value > 0)) {
    diag.add(label(*rect), "its XDim and YDim must be positive lengths");
    return {};
  }
  if (!s.m_Depth || !(s.m_Depth->m_value > 0) || !std::isfinite(s.m_Depth->m_value)) {
    diag.add(label(s), "its Depth must be a positive length");
    return {};
  }
  Vec3 d;
  if (!s.m_ExtrudedDirection) {
    diag.add(label(s), "its ExtrudedDirection is missing");
    return {};
  }
  if (!read_direction(s.m_ExtrudedDirection, Vec3::UnitZ(), diag, d)) return {};
  if (std::abs(std::abs(d.z()) - 1.0) > 1e-9) return {std::nullopt, "its body is extruded at a slant to its profile"};
  Pose X_EP = Pose::Identity();
  if (s.m_Position) {
    auto X = axis_placement(*s.m_Position, scale, diag);
    if (!X) return {};
    X_EP = *X;
  }
  Pose X_PQ = Pose::Identity();
  if (rect->m_Position) {
    auto X = axis_placement_2d(*rect->m_Position, scale, diag);
    if (!X) return {};
    X_PQ = *X;
  }
  const double depth = s.m_Depth->m_value * scale;
  ModelBox b;
  b.X_MB = X_EP * X_PQ * make_pose(Vec3(0, 0, d.z() * depth / 2));
  b.size = Vec3(rect->m_XDim->m_value * scale, rect->m_YDim->m_value * scale, depth);
  return {b, ""};
}

BoxResult bounding_box(const IfcBoundingBox& bb, double scale, Diagnostics& diag) {
  Vec3 corner;
  if (!read_point(bb.m_Corner, bb, "Corner", scale, diag, corner)) return {};
  if (!bb.m_XDim || !bb.m_YDim || !bb.m_ZDim || !(bb.m_XDim->m_value > 0) || !(bb.m_YDim->m_value > 0) ||
      !(bb.m_ZDim->m_value > 0)) {
    diag.add(label(bb), "its XDim, YDim and ZDim must be positive lengths");
    return {};
  }
  ModelBox b;
  b.size = Vec3(bb.m_XDim->m_value, bb.m_YDim->m_value, bb.m_ZDim->m_value) * scale;
  b.X_MB = make_pose(corner + b.size / 2);
  return {b, ""};
}

// The one box the product's representations give: its body's extruded rectangle, else a
// bounding box ("Box" representation).
BoxResult shape_box(const IfcProduct& product, double scale, Diagnostics& diag) {
  if (!product.m_Representation) return {std::nullopt, "it has no shape (Representation)"};
  std::vector<shared_ptr<IfcRepresentationItem>> solids, boxes, others;
  for (const auto& rep : product.m_Representation->m_Representations) {
    if (!rep) continue;
    for (const auto& item : rep->m_Items) {
      if (!item) continue;
      if (dynamic_pointer_cast<IfcExtrudedAreaSolid>(item)) solids.push_back(item);
      else if (dynamic_pointer_cast<IfcBoundingBox>(item)) boxes.push_back(item);
      else others.push_back(item);
    }
  }
  if (solids.size() > 1) return {std::nullopt, "its body is " + std::to_string(solids.size()) + " solids, not one box"};
  if (solids.size() == 1 && others.empty()) return extruded_box(*dynamic_pointer_cast<IfcExtrudedAreaSolid>(solids[0]), scale, diag);
  if (boxes.size() == 1) return bounding_box(*dynamic_pointer_cast<IfcBoundingBox>(boxes[0]), scale, diag);
  if (!others.empty()) {
    return {std::nullopt, std::string("its body is an ") + others.front()->className() +
                              ", not an extruded rectangle or a bounding box"};
  }
  return {std::nullopt, "it has no body geometry"};
}

}  // namespace

BoxResult product_box(const std::shared_ptr<IfcProduct>& product, double metres_per_unit, Diagnostics& diag) {
  if (!product->m_ObjectPlacement) return {std::nullopt, "it has no placement (ObjectPlacement)"};
  Pose X_ME;
  const std::size_t before = diag.size();
  BoxResult placed = placement_of(product->m_ObjectPlacement, metres_per_unit, diag, X_ME);
  if (!placed.box) return placed;
  BoxResult shape = shape_box(*product, metres_per_unit, diag);
  if (!shape.box || diag.size() != before) return shape;
  shape.box->X_MB = X_ME * shape.box->X_MB;
  return shape;
}

std::optional<ModelBox> upright(const ModelBox& b, double max_tilt) {
  const Mat3 R = b.X_MB.linear();
  int k = 0;
  for (int c = 1; c < 3; ++c) {
    if (std::abs(R(2, c)) > std::abs(R(2, k))) k = c;
  }
  if (std::abs(R(2, k)) < std::cos(max_tilt)) return std::nullopt;
  const int a = (k + 1) % 3, c = (k + 2) % 3;
  const Vec3 x = R.col(a);
  ModelBox out;
  out.size = Vec3(b.size[a], b.size[c], b.size[k]);
  out.X_MB = make_pose(b.X_MB.translation(), rot_z(std::atan2(x.y(), x.x())));
  return out;
}

}  // namespace mortar::ifc::internal
