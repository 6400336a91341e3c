#include "topic_first.hpp"

#include <algorithm>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

bool one_of(const std::string& w, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* x) { return w == x; });
}

bool request_verb(const std::string& w) {
  return one_of(w, {"put", "move", "stack", "place", "set", "stick", "take", "pick", "lay", "slide", "push", "shift",
                    "drop", "pop", "bring", "get", "turn", "rotate", "want", "need", "like"});
}

}  // namespace

std::optional<std::string> with_topic_in_place(std::string_view text) {
  std::string spaced(text);  // "the yellow cube - put it …": a dash between words parts like a comma
  for (std::size_t at = spaced.find(" - "); at != std::string::npos; at = spaced.find(" - ", at + 3)) spaced[at + 1] = ',';
  std::vector<std::string> toks = split_tokens(spaced);
  if (toks.size() < 5 || !one_of(toks[0], {"the", "that", "this", "those", "these"})) return std::nullopt;
  std::size_t cut = 1;  // the comma or dash that ends the topic
  while (cut < toks.size() && cut < 7 && toks[cut] != "," && toks[cut] != "-" && toks[cut] != ":") {
    // "the bricks go on the cart, …": a clause of its own, no topic
    if (request_verb(toks[cut]) || one_of(toks[cut], {"on", "onto", "to", "in", "at", "go", "goes", "is", "are", "from",
                                                       "with", "then", "and", "into", "over", "under"}))
      return std::nullopt;
    ++cut;
  }
  if (cut >= toks.size() || cut < 2 || toks[cut - 1] == "," || (toks[cut] != "," && toks[cut] != "-" && toks[cut] != ":"))
    return std::nullopt;
  // the pronoun that takes it up, right after a request verb ("stick it", "I want it", "move them")
  for (std::size_t k = cut + 1; k + 1 < toks.size() && k <= cut + 4; ++k) {
    if (!request_verb(toks[k]) || (toks[k + 1] != "it" && toks[k + 1] != "them")) continue;
    std::vector<std::string> out(toks.begin() + static_cast<long>(cut) + 1, toks.begin() + static_cast<long>(k) + 1);
    out.insert(out.end(), toks.begin(), toks.begin() + static_cast<long>(cut));
    out.insert(out.end(), toks.begin() + static_cast<long>(k) + 2, toks.end());
    std::string s;
    for (const auto& t : out) s += (s.empty() ? "" : " ") + t;
    return s;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
