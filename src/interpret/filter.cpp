#include "filter.hpp"

#include <algorithm>
#include <cctype>
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// The value of `attr` ("color" or "material") all of `names` share, or "".
std::string shared(const scene::Scene& scene, const std::vector<std::string>& names, bool colour) {
  std::string v;
  for (const auto& n : names) {
    const auto* o = scene.find(n);
    if (!o) return "";
    const std::string x = lower_case(colour ? o->color : o->material);
    if (x.empty() || (!v.empty() && x != v)) return "";
    v = x;
  }
  return v;
}

// True when some object of `type` lacks the value: the attribute then picks.
bool picks(const SceneIndex& idx, const std::string& type, const std::string& value, bool colour) {
  for (const auto& n : idx.of_type(type)) {
    const auto* o = idx.scene().find(n);
    if (o && lower_case(colour ? o->color : o->material) != value) return true;
  }
  return false;
}

// "the six small blocks in a grid", "the cool colours in a row": words that pick some of a
// kind by no one attribute they share leave the others where they stand (the task's exclude).
void leave_unpicked(const TaskFrame& f, Interpretation& r) {
  const auto& idx = *f.a.index;
  for (const auto& m : f.narrowed) {
    if (m.kind != Mention::Kind::kObject || m.names.size() < 2 || !(m.plural || m.count > 1)) continue;
    const std::string type = idx.type_of(m.names[0]);
    if (!idx.is_movable_type(type)) continue;
    const auto all = idx.of_type(type);
    if (m.names.size() >= all.size()) continue;
    for (auto& p : r.primitives) {
      const std::string op = p.value("op", "");
      const bool task = op == "GRID" || op == "LINEAR" || op == "STACK" || op == "WALL";
      const int count = p.contains("rows") && p.contains("columns") ? p.value("rows", 0) * p.value("columns", 0)
                        : p.contains("layers") && p.contains("per_layer") ? p.value("layers", 0) * p.value("per_layer", 0)
                                                                            : p.value("count", 0);
      if (!task || p.contains("objects") || p.contains("filter") || count != static_cast<int>(m.names.size())) continue;
      nlohmann::json ex = p.value("exclude", nlohmann::json::array());
      for (const auto& n : all) {
        if (std::find(m.names.begin(), m.names.end(), n) == m.names.end()) ex.push_back(n);
      }
      p["exclude"] = ex;
    }
    return;
  }
}

}  // namespace

void add_attribute_filter(const TaskFrame& f, Interpretation& r) {
  if (r.kind != Interpretation::Kind::kProgram || !r.primitives.is_array()) return;
  const auto& idx = *f.a.index;
  json filter = json::object();
  for (const auto& m : f.a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing || m.names.size() < 2) continue;
    const std::string type = !m.type.empty() ? m.type : idx.type_of(m.names[0]);
    if (!idx.is_movable_type(type) || m.names.size() >= idx.of_type(type).size()) continue;
    for (const bool colour : {true, false}) {
      const std::string v = shared(idx.scene(), m.names, colour);
      if (!v.empty() && picks(idx, type, v, colour)) filter[colour ? "colour" : "material"] = v;
    }
    if (!filter.empty()) break;
  }
  if (filter.empty()) {
    leave_unpicked(f, r);
    return;
  }
  for (auto& p : r.primitives) {
    const std::string op = p.value("op", "");
    const bool task = op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "CONTINUE" ||
                      (op == "PLACE" && !p.contains("objects"));
    if (!task || p.contains("objects") || p.contains("filter")) continue;
    p["filter"] = filter;
    // the colour says which; the planner finds where they lie (rearranging in place keeps its
    // surface: what stands on the target is no supply otherwise)
    if (!f.src && p.value("source", "") != p.value("target", "")) p.erase("source");
  }
}

}  // namespace mortar::interpret::internal
