#include "one_each.hpp"

#include <algorithm>
#include <limits>

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// "one on each", "one per tile", "one each", "one apiece", "each on its own".
bool says_one_each(const Analysis& a) {
  return a.has_seq("one on each") || a.has_seq("one onto each") || a.has_seq("one each") || a.has_seq("one apiece") ||
         a.has_seq("one per") || a.has_seq("one on every") || a.has_seq("each on its own") ||
         a.has_seq("one to each");
}

// The mention right after "on"/"onto": the supports.
const Mention* supports_named(const Analysis& a, const Mention& objects) {
  for (const auto& m : a.mentions) {
    if (m.begin <= objects.begin || m.begin == 0 || m.names.size() < 2) continue;
    const std::string& pv = a.at(m.begin - 1);
    if (pv == "on" || pv == "onto" || (pv == "of" && m.begin >= 2 && a.at(m.begin - 2) == "top")) return &m;
  }
  return nullptr;
}

// Pairs each object with a support, nearest pairs first, so the carries stay short.
std::vector<std::pair<std::string, std::string>> pair_nearest(const scene::Scene& scene, std::vector<std::string> objs,
                                                              std::vector<std::string> sups) {
  std::vector<std::pair<std::string, std::string>> out;
  while (!objs.empty()) {
    double best = std::numeric_limits<double>::max();
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < objs.size(); ++i) {
      for (std::size_t j = 0; j < sups.size(); ++j) {
        const double d = (scene.find(objs[i])->X_WO.translation() - scene.find(sups[j])->X_WO.translation()).norm();
        if (d < best) best = d, bi = i, bj = j;
      }
    }
    out.emplace_back(objs[bi], sups[bj]);
    objs.erase(objs.begin() + static_cast<std::ptrdiff_t>(bi));
    sups.erase(sups.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  return out;
}

}  // namespace

std::optional<Interpretation> one_on_each(const Analysis& a) {
  if (!says_one_each(a)) return std::nullopt;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kType || !a.index->is_movable_type(m.type) || m.names.size() < 2) continue;
    const Mention* sup = supports_named(a, m);
    if (!sup || sup->names.size() != m.names.size() || sup->names.size() > 8) return std::nullopt;
    for (const auto& n : sup->names) {
      if (std::find(m.names.begin(), m.names.end(), n) != m.names.end()) return std::nullopt;
    }
    json prog = json::array();
    for (const auto& [o, s] : pair_nearest(a.index->scene(), m.names, sup->names)) {
      prog.push_back({{"op", "PLACE"}, {"objects", json::array({o})}, {"on_top_of", s}});
    }
    return program(prog, 0.8);
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
