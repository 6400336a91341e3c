#include "vague_mover.hpp"

#include <algorithm>


namespace mortar::interpret::internal {

namespace {

bool is_one_of(const std::string& w, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* x) { return w == x; });
}

bool demonstrative(const std::string& w) { return is_one_of(w, {"this", "that", "these", "those", "other"}); }

// The word after the verb of a request that moves something ("put", "stack", "stick", "pick up").
std::size_t mover_start(const Analysis& a) {
  for (std::size_t i = 0; i < a.size() && i < 4; ++i) {
    const std::string& w = a.at(i);
    if (!is_one_of(w, {"put", "move", "stack", "place", "set", "stick", "pick", "take", "grab", "lift"})) continue;
    std::size_t k = i + 1;
    if (a.raw(k) == "up") ++k;
    return k;
  }
  return a.size();
}

// True when a mention is a word that points ("that one", "the other one", "this pile") rather
// than one that names ("the red one", "block A").
bool pointing_mention(const Analysis& a, const Mention& m) {
  if (m.kind == Mention::Kind::kPronoun) return true;
  if (m.by_name) return false;
  for (std::size_t i = m.begin; i < m.end; ++i) {
    if (demonstrative(a.raw(i))) return true;
  }
  return false;
}

// True when some object is named, not pointed at, anywhere in the words.
bool names_an_object(const Analysis& a) {
  return std::any_of(a.mentions.begin(), a.mentions.end(), [&](const Mention& m) {
    return m.kind != Mention::Kind::kMissing && !pointing_mention(a, m) && m.names.size() == 1 &&
           a.index->is_movable_type(a.index->type_of(m.names[0]));
  });
}

// The objects "the <kind>" may mean right after the verb ("stack the block on …"), when the
// kind has several and nothing else is said of it; else none.
std::vector<std::string> bare_definite(const Analysis& a, std::size_t k) {
  if (a.raw(k) != "the") return {};
  const std::string& noun = a.raw(k + 1);
  const std::string type = a.index->type_of_word(noun);
  if (type.empty() || !a.index->is_movable_type(type) || a.at(k + 1) != a.raw(k + 1)) return {};
  if (noun.size() > 1 && noun.back() == 's' && a.index->type_of_word(noun.substr(0, noun.size() - 1)) == type)
    return {};  // "the blocks": all of them
  const std::string& next = a.raw(k + 2);
  if (!(next.empty() || is_one_of(next, {"on", "onto", "to", "in", "into", "at", "next", "beside", "over", ".", "!",
                                         "up", "down", "atop", "near", "by"})))
    return {};
  // "the brick on the front right to table 2", "the one in the back left corner": a position
  // may say which
  for (std::size_t i = k + 2; i < a.size(); ++i) {
    if (is_one_of(a.at(i), {"front", "back", "left", "right", "corner", "middle", "center", "end", "near", "far"}) ||
        is_one_of(a.raw(i), {"nearest", "closest", "farthest", "furthest", "leftmost", "rightmost", "centre"}))
      return {};
  }
  auto all = a.index->of_type(type);
  return all.size() > 1 ? all : std::vector<std::string>{};
}

}  // namespace

std::optional<Interpretation> vague_mover(const Analysis& a, bool before) {
  if (before) return std::nullopt;
  const std::size_t k = mover_start(a);
  if (k >= a.size()) return std::nullopt;
  const std::string& w = a.raw(k);
  const bool points = (demonstrative(w) && w != "other") || (w == "the" && a.raw(k + 1) == "other");
  // ("stack them all", "get them reds lined up" with nothing before mean all of them)
  const bool pronoun = w == "it";
  if (points || (pronoun && !names_an_object(a))) {
    return clarify("Which object do you mean? Nothing has been said or built yet, so \"" + w +
                       (points && a.raw(k + 1) == "one" ? " one" : "") + "\" points at nothing: name it.",
                   a.index->movable_types());
  }
  const auto candidates = bare_definite(a, k);
  if (candidates.empty()) return std::nullopt;
  std::vector<std::string> choices(candidates.begin(), candidates.begin() + std::min<std::size_t>(candidates.size(), 6));
  return clarify("Which " + a.raw(k + 1) + " do you mean: " + or_list(choices) + "?", choices);
}

}  // namespace mortar::interpret::internal
