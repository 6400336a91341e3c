#include "collision_mesh.hpp"

#include <algorithm>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <vector>

namespace mortar::execute::internal {

std::shared_ptr<fcl::CollisionGeometryd> mesh_geometry(const scene::Mesh& mesh, double shrink) {
  const Vec3 half = ((mesh.hi() - mesh.lo()) / 2.0).cwiseMax(Vec3::Constant(1e-9));
  // Per axis, a scale that moves the bounding box's faces in by `shrink` (never through the centre).
  const Vec3 scale = ((half - Vec3::Constant(shrink)).cwiseMax(half * 0.5)).cwiseQuotient(half);
  std::vector<fcl::Vector3d> points;
  points.reserve(mesh.vertices.size());
  for (const Vec3& v : mesh.vertices) points.emplace_back(v.cwiseProduct(scale));
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    triangles.emplace_back(static_cast<std::size_t>(t[0]), static_cast<std::size_t>(t[1]), static_cast<std::size_t>(t[2]));
  }
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace mortar::execute::internal
