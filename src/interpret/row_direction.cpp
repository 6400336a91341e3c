#include "row_direction.hpp"

namespace mortar::interpret::internal {

namespace {

bool edge_word(const std::string& r) { return r == "edge" || r == "edges" || r == "side" || r == "sides" || r == "end"; }

// The word that relates the row to the edge, reading back from the edge's name over "the",
// "its", "table's", "hand": along, against, parallel, perpendicular …, or "".
std::string relation_before(const Analysis& a, std::size_t k) {
  for (std::size_t back = 1; back <= 4 && back <= k; ++back) {
    const std::string& r = a.raw(k - back);
    const std::string& c = a.at(k - back);
    if (r == "the" || r == "its" || r == "to" || r == "with" || r == "table's" || r == "bench's" || r == "hand" ||
        r == "-" || r == "of")
      continue;
    if (c == "perpendicular" || r == "perpendicular" || r == "transverse") return "perpendicular";
    if (r == "parallel") return "parallel";
    if (r == "along" || r == "against" || r == "beside" || r == "by" || r == "down" || r == "up" || r == "hugging" ||
        r == "alongside" || r == "lining" || r == "following")
      return "along";
    return "";
  }
  return "";
}

}  // namespace

EdgeRelation edge_relation_direction(const Analysis& a) {
  for (std::size_t k = 0; k + 1 < a.size(); ++k) {
    const std::string& r = a.raw(k);
    const bool side = r == "left" || r == "right";
    const bool depth = r == "front" || r == "back";
    if (!side && !depth) continue;
    // "the left edge", "the left-hand side", "the back of the table"
    std::size_t e = k + 1;
    if (a.raw(e) == "-" || a.raw(e) == "hand") ++e;
    if (a.raw(e) == "hand") ++e;
    const std::string rel = relation_before(a, k);
    if (rel.empty()) continue;
    if (!edge_word(a.raw(e)) && !(rel == "along" && a.raw(e) == "of")) continue;
    const bool runs_left_right = depth != (rel == "perpendicular");
    return {runs_left_right ? "left_right" : "front_back", rel != "along"};
  }
  return {};
}

}  // namespace mortar::interpret::internal
