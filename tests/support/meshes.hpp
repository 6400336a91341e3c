#pragma once
// Mesh files the tests write themselves (ASCII STL, OBJ and PLY), from boxes: a solid is a list
// of axis-aligned boxes, each 12 triangles, so an L, a ring or a portal is a few lines.
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace mortar::testing {

struct MeshBox {
  std::array<double, 3> lo, hi;  // [m]
};

struct Triangles {
  std::vector<std::array<double, 3>> v;
  std::vector<std::array<int, 3>> f;  // 0-based
};

inline Triangles triangles_of(const std::vector<MeshBox>& boxes) {
  Triangles t;
  // The 12 triangles of a box over its 8 corners (corner bit 0: x, bit 1: y, bit 2: z).
  static const int kFaces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const MeshBox& b : boxes) {
    const int base = static_cast<int>(t.v.size());
    for (int c = 0; c < 8; ++c) {
      t.v.push_back({(c & 1) ? b.hi[0] : b.lo[0], (c & 2) ? b.hi[1] : b.lo[1], (c & 4) ? b.hi[2] : b.lo[2]});
    }
    for (const auto& f : kFaces) t.f.push_back({base + f[0], base + f[1], base + f[2]});
  }
  return t;
}

inline void write_obj(const std::filesystem::path& file, const Triangles& t) {
  std::ofstream out(file);
  out << "# written by a mortar test\n";
  for (const auto& v : t.v) out << "v " << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& f : t.f) out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
}

inline void write_stl(const std::filesystem::path& file, const Triangles& t) {
  std::ofstream out(file);
  out << "solid test\n";
  for (const auto& f : t.f) {
    out << " facet normal 0 0 0\n  outer loop\n";
    for (int k : f) out << "   vertex " << t.v[static_cast<std::size_t>(k)][0] << " " << t.v[static_cast<std::size_t>(k)][1] << " " << t.v[static_cast<std::size_t>(k)][2] << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid test\n";
}

inline void write_ply(const std::filesystem::path& file, const Triangles& t) {
  std::ofstream out(file);
  out << "ply\nformat ascii 1.0\nelement vertex " << t.v.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << t.f.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : t.v) out << v[0] << " " << v[1] << " " << v[2] << "\n";
  for (const auto& f : t.f) out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

inline void write_text(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

// A square ring in the xy plane around the z axis: outer side `outer`, hole side `hole`,
// thickness `h` [m], centred on the origin.
inline std::vector<MeshBox> square_ring(double outer, double hole, double h) {
  const double a = outer / 2, b = hole / 2, z = h / 2;
  return {{{-a, -a, -z}, {a, -b, z}}, {{-a, b, -z}, {a, a, z}}, {{-a, -b, -z}, {-b, b, z}}, {{b, -b, -z}, {a, b, z}}};
}

}  // namespace mortar::testing
