#pragma once
// The collision shape of a scene object that names a mesh: its triangles in FCL's bounding-volume
// tree (fcl::BVHModel<OBBRSS>), shrunk toward the centre like the boxes so that objects that
// merely touch do not collide.
#include <fcl/narrowphase/collision_object.h>

#include <memory>

#include "mortar/scene/mesh.hpp"

namespace mortar::execute::internal {

// The mesh's triangles, each vertex's coordinate along the object's axes pulled in by `shrink`
// [m] at the faces of its bounding box (a box's faces move in by exactly that).
std::shared_ptr<fcl::CollisionGeometryd> mesh_geometry(const scene::Mesh& mesh, double shrink);

}  // namespace mortar::execute::internal
