#include "ellipsis.hpp"

#include <algorithm>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

bool one_of(const std::string& w, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* x) { return w == x; });
}

bool lending_verb(const std::string& w) { return one_of(w, {"put", "stack", "place", "set", "lay", "add", "pop", "stick"}); }

bool any_verb(const std::string& w) {
  return lending_verb(w) || one_of(w, {"move", "build", "make", "take", "pick", "turn", "rotate", "slide", "push",
                                       "shift", "align", "centre", "center", "undo", "go", "remove", "lift", "raise"});
}

bool place_word(const std::string& w) {
  return one_of(w, {"on", "onto", "to", "in", "into", "at", "next", "beside", "along", "atop", "behind", "under",
                    "over", "between", "near", "by", "left", "right", "front", "back"});
}

}  // namespace

std::string with_verb_and_place_of_before(const std::string& clause, const std::string& before) {
  const auto toks = split_tokens(clause);
  // "another red one", "a yellow brick", "one more blue one"
  if (toks.empty() || toks.size() > 6 || !one_of(toks[0], {"another", "a", "an", "one"})) return clause;
  if (std::any_of(toks.begin(), toks.end(), [](const std::string& t) { return any_verb(t) || place_word(t); }))
    return clause;
  const auto prev = split_tokens(before);
  const auto verb = std::find_if(prev.begin(), prev.end(), lending_verb);
  if (verb == prev.end()) return clause;
  // the place the step before ended with: from its last place word after the object to the end
  auto place = prev.end();
  for (auto it = verb + 1; it != prev.end(); ++it) {
    if (*it == "," || *it == "and") place = prev.end();
    else if (place == prev.end() && one_of(*it, {"on", "onto", "atop", "next", "beside", "behind"})) place = it;
  }
  if (place == prev.end()) return clause;
  std::string out = *verb;
  for (const auto& t : toks) out += " " + t;
  // "put the red cube on the white cube, then a green one": the next one goes on the pile, not
  // beside the red one on the white cube
  if (one_of(*place, {"on", "onto", "atop"})) return out + " on top";
  for (auto it = place; it != prev.end(); ++it) out += " " + *it;
  return out;
}

}  // namespace mortar::interpret::internal
