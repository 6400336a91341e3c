#include "group_narrowing.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

std::optional<std::string> narrowed_by_group(const Analysis& a, const Mention& m) {
  if (m.names.size() < 2 || m.type.empty() || m.plural || m.count > 1) return std::nullopt;
  const std::size_t all = a.index->of_type(m.type).size();
  std::optional<std::string> found;
  for (const auto& g : a.mentions) {
    if (&g == &m || g.begin == m.begin || !g.plural || g.names.size() < 2 || g.names.size() >= all) continue;
    if (g.kind != Mention::Kind::kType || g.type != m.type) continue;
    // "put the red one on the big blocks": a group where things go is no group to choose from
    const std::string& pv = g.begin > 0 ? a.raw(g.begin - 1) : a.raw(a.size());
    if (pv == "on" || pv == "onto" || pv == "to" || pv == "of" || pv == "beside" || pv == "atop" || pv == "over" ||
        pv == "into" || pv == "in" || pv == "at" || pv == "by" || pv == "near" || pv == "behind" || pv == "between")
      continue;
    std::vector<std::string> both;
    for (const auto& n : m.names) {
      if (std::find(g.names.begin(), g.names.end(), n) != g.names.end()) both.push_back(n);
    }
    if (both.size() != 1) continue;
    if (found && *found != both[0]) return std::nullopt;  // two groups that disagree
    found = both[0];
  }
  return found;
}

void drop_qualifying_groups(const Analysis& a, std::vector<Mention>& narrowed) {
  for (std::size_t g = 1; g < narrowed.size(); ++g) {
    const Mention& grp = narrowed[g];
    // ("…, five blocks in all" counts how many: no qualifier)
    if (!grp.plural || grp.names.size() < 2 || grp.begin == 0 || grp.kind == Mention::Kind::kPronoun || grp.count > 0)
      continue;
    const std::string& before = a.raw(grp.begin - 1);
    // "…, small ones only", "… - the small ones": said after the objects, apart from them
    // (or right after the phrase before it, the dash between them dropped: "… the red one - the small ones")
    const bool apposition = narrowed[g - 1].end == grp.begin;
    if (before != "," && before != ":" && !apposition) continue;
    std::size_t named = 0;
    bool all_in = true;
    for (std::size_t k = 0; k < g; ++k) {
      const Mention& m = narrowed[k];
      if (m.kind != Mention::Kind::kObject || m.names.size() != 1 || !a.index->is_movable_type(a.index->type_of(m.names[0])))
        continue;
      ++named;
      all_in = all_in && std::find(grp.names.begin(), grp.names.end(), m.names[0]) != grp.names.end();
    }
    if (named >= 1 && all_in) narrowed.erase(narrowed.begin() + static_cast<long>(g--));
  }
}

}  // namespace mortar::interpret::internal
