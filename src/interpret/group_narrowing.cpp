#include "group_narrowing.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

std::optional<std::string> narrowed_by_group(const Analysis& a, const Mention& m) {
  if (m.names.size() < 2 || m.type.empty()) return std::nullopt;
  const std::size_t all = a.index->of_type(m.type).size();
  std::optional<std::string> found;
  for (const auto& g : a.mentions) {
    if (&g == &m || g.begin == m.begin || !g.plural || g.names.size() < 2 || g.names.size() >= all) continue;
    if (g.kind != Mention::Kind::kType || g.type != m.type) continue;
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

}  // namespace mortar::interpret::internal
