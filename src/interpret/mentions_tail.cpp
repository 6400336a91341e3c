#include "mentions_tail.hpp"

#include <algorithm>
#include <cctype>

namespace mortar::interpret::internal {

namespace {

// The last '_'-separated part of a name, lower-case: "deck" of "Layout_Deck"; "" for a name of
// one part or one ending in a number or a letter ("Row_3", "Pile_B" name by their whole).
std::string last_part(std::string_view name) {
  const auto cut = name.rfind('_');
  if (cut == std::string_view::npos || cut + 3 > name.size()) return "";
  std::string out;
  for (char c : name.substr(cut + 1)) {
    if (!std::isalpha(static_cast<unsigned char>(c))) return "";
    out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  }
  return out;
}

bool is_definite(const std::string& w) { return w == "the" || w == "that" || w == "this" || w == "our"; }

}  // namespace

void add_name_tail_mentions(const Sentence& s, const SceneIndex& index, std::vector<Mention>& out) {
  const auto& w = s.words;
  for (std::size_t i = 1; i < w.size(); ++i) {
    // only after "the": "deck" alone may be a verb or part of a phrase
    if (covered_by_mention(out, i) || w[i].is_num || !is_definite(w[i - 1].w)) continue;
    if (!index.type_of_word(w[i].raw).empty() || !index.type_of_word(w[i].w).empty()) continue;
    // "the crate blocks": the name before a noun says where they are; that reading is the noun's
    if (i + 1 < w.size() && !index.type_of_word(w[i + 1].w).empty()) continue;
    // "the tower" by Scaffold_Tower is the tower that stands: a lexicon word keeps its meaning
    if (!canonical(w[i].raw).empty()) continue;
    std::vector<std::string> names;
    for (const auto& o : index.scene().objects()) {
      const std::string tail = last_part(o.name);
      if (!tail.empty() && (tail == w[i].raw || tail + "s" == w[i].raw)) names.push_back(o.name);
    }
    if (names.size() != 1) continue;  // "the bench" with two benches is for the type reader
    Mention m;
    m.kind = Mention::Kind::kObject;
    m.names = names;
    m.by_name = true;
    m.definite = true;
    m.begin = i - 1;
    m.head = i;
    m.name_begin = i;
    m.end = i + 1;
    out.insert(std::upper_bound(out.begin(), out.end(), m,
                                [](const Mention& a, const Mention& b) { return a.begin < b.begin; }),
               m);
  }
}

}  // namespace mortar::interpret::internal
