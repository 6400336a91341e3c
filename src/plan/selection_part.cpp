#include "selection_part.hpp"

#include <algorithm>

namespace mortar::plan::internal {

namespace {

// Objects standing over one another (a wall's column, a tower) form one unit: "the left one" of
// two towers is a whole tower, "the left half" of a wall whole columns.
std::vector<std::vector<const Placement*>> units_of(const std::vector<const Placement*>& placed) {
  std::vector<std::vector<const Placement*>> units;
  for (const Placement* p : placed) {
    const Vec3 c = p->X_W_to.translation();
    auto same = std::find_if(units.begin(), units.end(), [&](const auto& u) {
      const Vec3 d = u.front()->X_W_to.translation() - c;
      return d.x() * d.x() + d.y() * d.y() < 0.01 * 0.01;
    });
    if (same == units.end()) units.push_back({p});
    else same->push_back(p);
  }
  return units;
}

// The outward direction of that side of the table in the world (CONTRACT §2: left −x, right
// +x, front −y, back +y of the table's own frame); the world's axes with no table.
Vec3 side_direction(const std::string& side, const scene::Object* table) {
  Vec3 d = side == "left" ? Vec3(-1, 0, 0) : side == "right" ? Vec3(1, 0, 0) : side == "front" ? Vec3(0, -1, 0) : Vec3(0, 1, 0);
  return table ? Vec3(table->X_WO.rotation() * d) : d;
}

std::size_t how_many(const primitives::Selection& sel, std::size_t n) {
  return sel.half ? std::max<std::size_t>(1, n / 2) : static_cast<std::size_t>(sel.count);
}

}  // namespace

Expected<std::vector<std::string>> select_part(const Layout& layout, const primitives::Selection& sel,
                                               const scene::Scene& scene) {
  if (layout.placements.empty()) {
    return Error(ErrorCode::kInfeasible, "There is nothing in the plan yet to choose from. First say what to build.");
  }
  // the whole plan: "the left one" of two towers built as several placements
  std::vector<const Placement*> placed;
  for (const auto& p : layout.placements) placed.push_back(&p);
  int task = -1;  // the last task with a table: the frame of the side words
  for (std::size_t t = 0; t < layout.tasks.size(); ++t) {
    if (scene.find(layout.tasks[t].target)) task = static_cast<int>(t);
  }
  std::vector<std::string> out;
  if (!sel.end.empty()) {
    const std::size_t k = how_many(sel, placed.size());
    if (k > placed.size()) {
      return Error(ErrorCode::kInfeasible, "The plan places only " + std::to_string(placed.size()) +
                                               " objects, so there are no " + std::to_string(k) + " to choose.");
    }
    if (sel.end == "last") std::reverse(placed.begin(), placed.end());
    for (std::size_t i = 0; i < k; ++i) out.push_back(placed[i]->object);
    return out;
  }
  auto units = units_of(placed);
  const std::size_t k = how_many(sel, units.size());
  if (k >= units.size() && units.size() > 1) {
    return Error(ErrorCode::kInfeasible, "The last arrangement has only " + std::to_string(units.size()) +
                                             " columns or towers side by side, so I cannot take " +
                                             std::to_string(k) + " of them from the " + sel.side + ".");
  }
  const scene::Object* table = task >= 0 && task < static_cast<int>(layout.tasks.size())
                                   ? scene.find(layout.tasks[static_cast<std::size_t>(task)].target)
                                   : nullptr;
  const Vec3 dir = side_direction(sel.side, table);
  std::stable_sort(units.begin(), units.end(), [&](const auto& a, const auto& b) {
    return a.front()->X_W_to.translation().dot(dir) > b.front()->X_W_to.translation().dot(dir) + 1e-6;
  });
  for (std::size_t u = 0; u < k && u < units.size(); ++u) {
    for (const Placement* p : units[u]) out.push_back(p->object);
  }
  return out;
}

}  // namespace mortar::plan::internal
