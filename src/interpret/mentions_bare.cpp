#include "mentions_bare.hpp"

#include <algorithm>
#include <cctype>
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

// The movable objects whose colour, material or label is the word (as said, else alike).
std::vector<std::string> with_attribute(const Word& w, const SceneIndex& index) {
  std::vector<std::string> exact, alike;
  for (const auto& o : index.scene().objects()) {
    if (!index.is_movable_type(lower_case(o.type))) continue;
    for (const std::string& v : {lower_case(o.color), lower_case(o.material), lower_case(o.label)}) {
      if (v.empty()) continue;
      if (v == w.raw) exact.push_back(o.name);
      else if (!w.w.empty() && v == w.w) alike.push_back(o.name);
    }
  }
  return exact.empty() ? alike : exact;
}

}  // namespace

void add_bare_attribute_mentions(const Sentence& s, const SceneIndex& index, std::vector<Mention>& out) {
  const auto& w = s.words;
  bool added = false;
  std::vector<std::string> said_types;  // the movable kinds the sentence names
  for (const auto& m : out) {
    std::string t = !m.type.empty() ? m.type : m.names.empty() ? "" : index.type_of(m.names[0]);
    if (index.is_movable_type(t) && std::find(said_types.begin(), said_types.end(), t) == said_types.end())
      said_types.push_back(t);
  }
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (covered_by_mention(out, i) || w[i].is_num) continue;
    // a noun (or "one") after it makes it an adjective the mention finder has read already
    if (i + 1 < w.size() && (!index.type_of_word(w[i + 1].w).empty() || w[i + 1].raw == "one" ||
                             w[i + 1].raw == "ones" || w[i + 1].raw == "wall" || w[i + 1].w == "stack"))
      continue;
    auto names = with_attribute(w[i], index);
    if (names.empty()) continue;
    // "the blocks: green, then blue, then red": the kind the sentence is about, when bricks are red too
    for (const auto& t : said_types) {
      std::vector<std::string> same;
      for (const auto& n : names) {
        if (index.type_of(n) == t) same.push_back(n);
      }
      if (!same.empty()) {
        names = same;
        break;
      }
    }
    Mention m;
    m.kind = names.size() == 1 ? Mention::Kind::kObject : Mention::Kind::kType;
    m.names = names;
    m.type = names.size() == 1 ? "" : lower_case(index.scene().find(names[0])->type);
    m.by_name = names.size() == 1;
    m.begin = i;
    m.head = i;
    m.end = i + 1;
    if (i > 0 && (w[i - 1].w == "the" || w[i - 1].w == "that" || w[i - 1].w == "this" || w[i - 1].w == "those" ||
                  w[i - 1].w == "these")) {
      m.begin = i - 1;
      m.definite = true;
    }
    // "the reds", "five of the greys", "all the blues": a colour as a noun means all of them
    const std::string& r = w[i].raw;
    m.plural = names.size() > 1 && r.size() > 2 && r.back() == 's' && r != w[i].w;
    if (names.size() > 1 && i > 1 && (w[i - 1].w == "the" || w[i - 1].w == "those") &&
        (w[i - 2].w == "all" || w[i - 2].w == "of"))
      m.plural = true;
    // "five of the greys": so many of them
    if (m.plural && i > 2 && w[i - 2].w == "of" && w[i - 3].is_num && w[i - 3].num >= 1 &&
        w[i - 3].num == static_cast<int>(w[i - 3].num)) {
      m.count = static_cast<int>(w[i - 3].num);
      m.begin = i - 3;
    }
    // "4 yellows", "4 red in a row": a bare count before a colour word counts them (no length
    // lacking a unit)
    const bool counted = i > 0 && w[i - 1].is_num && w[i - 1].num >= 1 &&
                         w[i - 1].num == static_cast<int>(w[i - 1].num) && !covered_by_mention(out, i - 1);
    if (counted && !m.plural && names.size() > 1 && w[i - 1].num > 1) m.plural = true;
    if (m.plural && m.count == 0 && counted) {
      m.count = static_cast<int>(w[i - 1].num);
      m.begin = i - 1;
    }
    out.push_back(m);
    added = true;
  }
  if (added) {
    std::stable_sort(out.begin(), out.end(), [](const Mention& x, const Mention& y) { return x.begin < y.begin; });
  }
}

}  // namespace mortar::interpret::internal
