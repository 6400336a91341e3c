#pragma once
// Scenes of issue 9 (copied from the development set into tests/data/scenes9) and a helper
// that applies a program and plans its motions, so a result is known to be reachable.
#include "plan_fixture.hpp"
#include "../support/scenes.hpp"

namespace mortar::plan::testing {

inline scene::Scene load9(const std::string& name) { return mortar::testing::load_data("scenes9/" + name); }

// The layout after `program`, checked and with every motion reachable; else the error.
inline Expected<Layout> apply_reachable(const Layout& start, const std::string& program, const scene::Scene& s) {
  auto l = apply(start, program, s);
  if (!l) return l;
  auto m = plan_motions(*l, s, make_arm(s));
  if (!m) return m.error();
  return l;
}

inline const Placement* placement_of(const Layout& l, const std::string& name) {
  const int i = l.index_of(name);
  return i < 0 ? nullptr : &l.placements[static_cast<std::size_t>(i)];
}

// Footprint of a planned object on a table, in the table's frame: x0, x1, y0, y1.
inline std::array<double, 4> extent_on(const Layout& l, const scene::Scene& s, const std::string& table) {
  const scene::Object& t = *s.find(table);
  const Pose X_TW = (t.X_WO * Eigen::Translation3d(0, 0, t.size.z() / 2)).inverse();
  std::array<double, 4> e{1e9, -1e9, 1e9, -1e9};
  for (const auto& p : l.placements) {
    const Box b = s.find(p.object)->box_at(p.X_W_to);
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const Vec3 c = X_TW * (b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), 0));
        e[0] = std::min(e[0], c.x()); e[1] = std::max(e[1], c.x());
        e[2] = std::min(e[2], c.y()); e[3] = std::max(e[3], c.y());
      }
    }
  }
  return e;
}

}  // namespace mortar::plan::testing
