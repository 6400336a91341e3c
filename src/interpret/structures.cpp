#include "structures.hpp"
#include "lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

// The first support of another kind down an object's chain (the table under a pile).
std::string base_support(const scene::Scene& scene, const std::string& name) {
  const std::string type = lower_case(scene.find(name)->type);
  for (const auto& s : scene.support_chain(name)) {
    if (lower_case(scene.find(s)->type) != type) return s;
  }
  return "";
}

bool is_work_table(const scene::Scene& scene, const std::string& name) {
  return is_work_surface_kind(lower_case(scene.find(name)->type));
}

// True when the objects stand in one straight line, each touching or within a joint of the next.
// The line may run in any direction on the table (a course laid at 30° to the world's axes is
// still a course): it is the line through the two objects farthest apart.
bool in_a_course(const scene::Scene& scene, const std::vector<std::string>& names, bool gapped) {
  if (names.size() < 2) return true;
  std::vector<Vec3> at;
  for (const auto& n : names) at.push_back(scene.find(n)->X_WO.translation());
  Vec3 from = at[0], to = at[1];
  for (std::size_t i = 0; i < at.size(); ++i) {
    for (std::size_t j = i + 1; j < at.size(); ++j) {
      if ((at[j] - at[i]).head<2>().norm() > (to - from).head<2>().norm()) from = at[i], to = at[j];
    }
  }
  Vec3 u = to - from;
  u.z() = 0.0;
  if (u.norm() < 1e-9) return false;  // two objects at one spot are no course
  u.normalize();
  std::vector<double> along;
  for (const auto& p : at) {
    Vec3 d = p - from;
    d.z() = 0.0;
    if ((d - d.dot(u) * u).norm() > 0.02) return false;
    along.push_back(d.dot(u));
  }
  std::sort(along.begin(), along.end());
  const auto* o = scene.find(names[0]);
  const double longest = std::max(o->size.x(), o->size.y());
  // a row may be laid with gaps (pavers on 250 mm centres), up to half an object's length
  for (std::size_t k = 1; k < along.size(); ++k) {
    if (along[k] - along[k - 1] > (gapped ? 1.5 : 1.0) * longest + 0.013) return false;
  }
  return true;
}

// The piles among `names` that stand one on the other on `support`, bottom first (two or more).
std::vector<std::vector<std::string>> piles_on(const scene::Scene& scene, const std::string& support,
                                               const std::vector<std::string>& names) {
  std::vector<std::vector<std::string>> out;
  for (const auto& n : names) {
    if (scene.support_of(n) != support) continue;
    std::vector<std::string> pile = {n};
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& m : names) {
        if (scene.support_of(m) == pile.back()) {
          pile.push_back(m);
          grew = true;
          break;
        }
      }
    }
    if (pile.size() >= 2) out.push_back(pile);
  }
  return out;
}

}  // namespace

std::string structure_noun(StandingStructure::Kind k) {
  return k == StandingStructure::Kind::kWall ? "wall" : k == StandingStructure::Kind::kTower ? "tower" : "row";
}

std::vector<StandingStructure> standing_structures(const SceneIndex& index, bool gapped_rows) {
  const auto& scene = index.scene();
  // objects of one kind on one work table, grouped by height (courses)
  std::map<std::pair<std::string, std::string>, std::map<long, std::vector<std::string>>> groups;
  for (const auto& type : index.movable_types()) {
    for (const auto& n : index.of_type(type)) {
      const std::string sup = base_support(scene, n);
      if (sup.empty() || !is_work_table(scene, sup)) continue;
      const long z = std::lround(scene.find(n)->X_WO.translation().z() * 1000.0 / 5.0);  // 5 mm bins
      groups[{sup, type}][z].push_back(n);
    }
  }
  std::vector<StandingStructure> out;
  for (const auto& [key, courses] : groups) {
    StandingStructure s;
    s.support = key.first;
    s.type = key.second;
    // one pile among loose objects of its kind (a tower with a spare block beside it) is a tower
    std::vector<std::string> all;
    for (const auto& [z, names] : courses) all.insert(all.end(), names.begin(), names.end());
    const auto piles = piles_on(scene, s.support, all);
    if (piles.size() == 1 && piles[0].size() < all.size()) {
      s.kind = StandingStructure::Kind::kTower;
      s.objects = piles[0];
      s.layers = static_cast<int>(s.objects.size());
      s.per_layer = 1;
      out.push_back(s);
      continue;
    }
    std::size_t widest = 0;
    bool courses_ok = true;
    for (const auto& [z, names] : courses) {
      for (const auto& n : names) s.objects.push_back(n);
      widest = std::max(widest, names.size());
      courses_ok = courses_ok && in_a_course(scene, names, gapped_rows && courses.size() == 1);
    }
    if (!courses_ok) continue;
    s.layers = static_cast<int>(courses.size());
    s.per_layer = static_cast<int>(widest);
    s.top_short = static_cast<int>(widest - courses.rbegin()->second.size());
    if (s.objects.size() < 2) continue;
    if (widest == 1) s.kind = StandingStructure::Kind::kTower;
    else if (s.layers == 1) s.kind = StandingStructure::Kind::kRow;
    else s.kind = StandingStructure::Kind::kWall;
    // loose objects spread over a table are no structure: a tower stands one on the other
    if (s.kind == StandingStructure::Kind::kTower && scene.support_of(s.objects.back()) != s.objects[s.objects.size() - 2])
      continue;
    out.push_back(s);
  }
  return out;
}

}  // namespace mortar::interpret::internal
