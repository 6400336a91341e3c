// Mesh files through Assimp: every mesh of the file's scene graph, each with its node's
// transform, as one triangle list; points and lines are dropped (Assimp's SortByPType), polygons
// triangulated. Assimp prints nothing (no logger is attached).
#include "mortar/scene/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace mortar::scene {

namespace {

void gather(const aiScene& s, const aiNode& node, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 X = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& m = *s.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < m.mNumVertices; ++v) {
      const aiVector3D p = X * m.mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f) {
      const aiFace& face = m.mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.triangles.push_back({base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                               base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) gather(s, *node.mChildren[c], X, out);
}

}  // namespace

Vec3 Mesh::lo() const {
  Vec3 lo = Vec3::Constant(0.0);
  if (!vertices.empty()) lo = vertices.front();
  for (const Vec3& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Vec3 Mesh::hi() const {
  Vec3 hi = Vec3::Constant(0.0);
  if (!vertices.empty()) hi = vertices.front();
  for (const Vec3& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

Expected<Mesh> read_mesh(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path file = fs::absolute(path, ec);
  const std::string name = "the mesh file '" + path + "'";
  if (ec || !fs::exists(file, ec)) return Error(ErrorCode::kBadInput, name + " does not exist");
  if (fs::is_directory(file, ec)) return Error(ErrorCode::kBadInput, name + " is a folder, not a file");
  Assimp::Importer importer;
  // Keep what was drawn: no welding or normal generation changes the triangles.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* s = importer.ReadFile(file.string(), aiProcess_Triangulate | aiProcess_SortByPType);
  if (!s || !s->mRootNode) {
    return Error(ErrorCode::kBadInput, name + " cannot be read as STL, OBJ or PLY (" + importer.GetErrorString() + ")");
  }
  Mesh mesh;
  mesh.file = file.lexically_normal().string();
  gather(*s, *s->mRootNode, aiMatrix4x4(), mesh);
  if (mesh.triangles.empty()) return Error(ErrorCode::kBadInput, name + " holds no triangles");
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      return Error(ErrorCode::kBadInput, name + " has a vertex that is not a finite number (vertex " + std::to_string(i + 1) + ")");
    }
  }
  const Vec3 centre = (mesh.lo() + mesh.hi()) / 2.0;
  for (Vec3& v : mesh.vertices) v -= centre;
  return mesh;
}

}  // namespace mortar::scene
