#include "label_kind.hpp"

#include <algorithm>
#include <utility>

namespace mortar::interpret::internal {

bool label_is_kind(const SceneIndex& index, const std::vector<std::string>& names) {
  if (names.size() < 2) return false;
  const std::string type = index.type_of(names[0]);
  if (type.empty() || !index.is_movable_type(type)) return false;
  const bool one_kind =
      std::all_of(names.begin(), names.end(), [&](const std::string& n) { return index.type_of(n) == type; });
  return one_kind && index.of_type(type).size() == names.size();
}

void as_kind(Mention& m, const std::vector<Word>& w, const std::string& type, std::vector<std::string> names) {
  m.kind = Mention::Kind::kType;
  m.type = type;
  m.by_name = false;
  m.names = std::move(names);
  const std::string& noun = w[m.head].raw;
  m.plural = noun.size() > 1 && noun.back() == 's';
  if (m.end < w.size()) {
    const std::string& next = w[m.end].raw;
    if (next == "tower" || next == "stack" || next == "pile" || next == "wall" || next == "row" || next == "line" ||
        next == "grid" || next == "column")
      m.plural = true;
  }
}

}  // namespace mortar::interpret::internal
