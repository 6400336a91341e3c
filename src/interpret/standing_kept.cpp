#include "standing_kept.hpp"

#include <algorithm>

#include "structures.hpp"

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

// True when some mention of the sentence names one of the structure's objects.
bool mentioned(const TaskFrame& f, const StandingStructure& s) {
  for (const auto& m : f.a.mentions) {
    for (const auto& n : m.names) {
      if (contains(s.objects, n)) return true;
    }
  }
  return false;
}

bool takes_from_supplies(const json& p) {
  const std::string op = p.value("op", "");
  const bool task = op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "PLACE";
  return task && !p.contains("source") && !p.contains("objects") && !p.contains("on_top_of_placed");
}

}  // namespace

void keep_standing(const TaskFrame& f, Interpretation& r) {
  if (r.kind != Interpretation::Kind::kProgram || !r.primitives.is_array()) return;
  const SceneIndex& idx = *f.a.index;
  std::vector<std::string> keep;
  for (const auto& s : standing_structures(idx)) {
    if (s.kind == StandingStructure::Kind::kRow || s.layers < 2 || is_supply(idx, s.support)) continue;
    if (mentioned(f, s)) continue;
    keep.insert(keep.end(), s.objects.begin(), s.objects.end());
  }
  if (keep.empty()) return;
  for (auto& p : r.primitives) {
    if (!takes_from_supplies(p)) continue;
    json ex = p.value("exclude", json::array());
    for (const auto& n : keep) {
      if (std::find(ex.begin(), ex.end(), json(n)) == ex.end()) ex.push_back(n);
    }
    if (ex.size() <= 100) p["exclude"] = ex;
  }
}

}  // namespace mortar::interpret::internal
