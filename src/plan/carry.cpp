#include "carry.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::plan::internal {

namespace {

constexpr double kFlatPiece = 0.02;  // [m] thinner than this is a tile or a marker: it stays
constexpr double kRestTol = 0.002;   // [m] a placement this close above a top stands on it

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// A base that may be carried: a piece standing on something, with nothing of the scene on it
// (a standing column cannot move in one pass: its top must be picked first but set down last).
bool carriable(const scene::Scene& scene, const std::string& name) {
  const scene::Object* o = scene.find(name);
  return o && !scene.support_of(name).empty() && o->size.z() >= kFlatPiece && scene.supported_by(name).empty();
}

}  // namespace

std::vector<std::string> carried_bases(const Layout& layout, const std::vector<std::string>& names,
                                       const scene::Scene& scene) {
  std::vector<std::string> out;
  auto taken = [&](const std::string& n) { return contains(names, n) || contains(out, n) || layout.index_of(n) >= 0; };
  for (const auto& n : names) {
    const int i = layout.index_of(n);
    if (i < 0) continue;
    const Placement& p = layout.placements[static_cast<std::size_t>(i)];
    const Box top = scene.find(n)->box_at(p.X_W_to);
    for (const auto& o : scene.objects()) {
      if (taken(o.name) || !carriable(scene, o.name)) continue;
      const Box b = o.box();
      if (std::abs(b.top_z() - top.bottom_z()) < kRestTol && footprints_overlap(top, b)) out.push_back(o.name);
    }
  }
  return out;
}

void order_carried_first(Layout& layout, const std::vector<std::string>& bases, const scene::Scene& scene) {
  auto box_to = [&](int k) {
    const Placement& p = layout.placements[static_cast<std::size_t>(k)];
    return scene.find(p.object)->box_at(p.X_W_to);
  };
  for (const auto& base : bases) {
    const int from = layout.index_of(base);
    if (from < 0) continue;
    const Box under = box_to(from);
    int to = from;
    for (int k = 0; k < from; ++k) {
      const Box b = box_to(k);
      if (std::abs(b.bottom_z() - under.top_z()) < kRestTol && footprints_overlap(b, under)) { to = k; break; }
    }
    if (to == from) continue;
    const Placement p = layout.placements[static_cast<std::size_t>(from)];
    layout.placements.erase(layout.placements.begin() + from);
    layout.placements.insert(layout.placements.begin() + to, p);
  }
}

}  // namespace mortar::plan::internal
