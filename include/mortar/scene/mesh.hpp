#pragma once
// A scene object's shape when it is not a box: triangles read from a mesh file (STL, OBJ or PLY,
// through Assimp). The collision model (mortar::execute) and the studio draw these triangles; the
// object's box (`size`) still serves for grasping, placing, supports and physics, so the mesh
// must lie inside it.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/core/pose.hpp"

namespace mortar::scene {

struct Mesh {
  std::string file;                        // the file it was read from, resolved (absolute)
  std::vector<Vec3> vertices;              // [m] in the object's frame
  std::vector<std::array<int, 3>> triangles;  // indices into vertices

  Vec3 lo() const;  // the corners of the vertices' bounding box [m]
  Vec3 hi() const;
};

// Reads every triangle of every mesh in the file (metres, the file's own axes) and moves them so
// that the centre of their bounding box is the origin (the object's pose is its box's centre).
// A file that is missing, unreadable, holds no triangle or a vertex that is not a finite number
// gets an error whose message names the file and says what is wrong.
Expected<Mesh> read_mesh(const std::string& path);

}  // namespace mortar::scene
