#include "non_requests.hpp"

#include <algorithm>
#include <vector>

#include "exception_words.hpp"
#include "mortar/core/words.hpp"
#include "lexicon.hpp"
#include "task_parse.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

using namespace exception_words;  // NOLINT: the shared words of the left-out readers

bool negated_verb(const std::string& w) {
  return w == "move" || w == "touch" || w == "use" || w == "shift" || w == "take" || w == "put" || w == "stack" ||
         w == "place" || w == "pick" || w == "lift" || w == "rotate" || w == "turn" || w == "knock";
}

bool filler(const std::string& w) {
  return w == "please" || w == "pls" || w == "and" || w == "now" || w == "ok" || w == "okay" || w == "but" ||
         w == "just" || w == "oh" || w == "hey" || w == "so";
}

bool copula(const std::string& t) {
  return t == "'s" || t == "is" || t == "are" || t == "sits" || t == "stands" || t == "lies" || t == "was" ||
         t == "were";
}

bool command_word(const std::string& t) {
  const std::string c = canonical(t);
  return c == "put" || c == "pick" || c == "build" || c == "move" || c == "rotate" || c == "align" || t == "stack";
}

}  // namespace

std::optional<std::string> only_left_alone(std::string_view text, const SceneIndex& index) {
  const std::vector<Token> t = tokens(text);
  std::size_t k = 0;
  while (k < t.size() && filler(t[k].w)) ++k;
  std::size_t verb = 0;
  if (at(t, k, "dont") || at(t, k, "never")) verb = k + 1;
  else if (at(t, k, "do") && at(t, k + 1, "not")) verb = k + 2;
  if (verb == 0 || verb >= t.size() || !negated_verb(t[verb].w)) return std::nullopt;
  std::size_t j = verb + 1;
  if (at(t, j, "up")) ++j;  // "don't pick up the …"
  Phrase p;
  if (!read_left_out(index, t, j, "", p) || p.less) return std::nullopt;
  std::size_t e = p.last + 1;
  static const char* const kTail[] = {"where", "it", "they", "is", "are", "stands", "alone", "in", "place",
                                      "there", "please", "pls", "thanks", "ok", "for", "now"};
  for (; e < t.size(); ++e) {
    if (std::none_of(std::begin(kTail), std::end(kTail), [&](const char* w) { return t[e].w == w; })) break;
  }
  if (e < t.size()) return std::nullopt;  // "don't move the grey one, stack the others": a task follows
  std::vector<std::string> names;
  for (const auto& o : index.scene().objects()) {
    if (!index.is_movable_type(index.type_of(o.name))) continue;
    const bool by_colour = std::find(p.colours.begin(), p.colours.end(), o.color) != p.colours.end();
    if (by_colour || std::find(p.names.begin(), p.names.end(), o.name) != p.names.end()) names.push_back(o.name);
  }
  if (names.empty() || names.size() > 6) return std::nullopt;
  return "All right, I will leave " + and_list(names) + (names.size() == 1 ? " where it is" : " where they are") +
         ". That asks for nothing to be planned, so the plan stays as it was; tell me what to build or move.";
}

std::optional<Interpretation> hands_to_a_person(std::string_view text, const SceneIndex& index, const Context& ctx) {
  const auto toks = split_tokens(text);
  bool to_me = false;
  for (std::size_t i = 0; i + 1 < toks.size(); ++i) {
    const std::string& v = toks[i];
    const bool giving = v == "bring" || v == "give" || v == "hand" || v == "pass" || v == "fetch" || v == "get";
    if ((giving && (toks[i + 1] == "me" || toks[i + 1] == "us")) ||
        ((v == "to" || v == "over") && toks[i + 1] == "me" && (i + 2 == toks.size() || toks[i + 2] == ".")))
      to_me = true;
  }
  if (!to_me) return std::nullopt;
  const Analysis a = make_analysis(text, index, ctx);
  if (has_place_location(a)) return std::nullopt;  // "bring me a brick on the deck table"
  std::vector<std::string> surfaces;
  for (const auto& o : index.scene().objects()) {
    if (!index.is_movable_type(index.type_of(o.name))) surfaces.push_back(o.name);
  }
  return clarify("I cannot hand anything to a person: I can only put it on a surface here. Where should I put it" +
                     std::string(surfaces.empty() ? "?" : ": " + or_list(surfaces) + "?"),
                 surfaces);
}

std::string without_statements(std::string_view text) {
  const auto toks = split_tokens(text);
  std::vector<std::pair<std::size_t, std::size_t>> parts;  // comma-delimited, [begin, end)
  std::size_t b = 0;
  for (std::size_t i = 0; i <= toks.size(); ++i) {
    if (i == toks.size() || toks[i] == ",") {
      parts.push_back({b, i});
      b = i + 1;
    }
  }
  if (parts.size() < 2) return std::string(text);
  std::vector<bool> drop(parts.size(), false);
  bool any = false;
  for (std::size_t p = 1; p < parts.size(); ++p) {
    const auto [s, e] = parts[p];
    if (e <= s + 2) continue;
    const std::string& first = toks[s];
    if (first != "the" && first != "it" && first != "that" && first != "this" && first != "they" && first != "those")
      continue;
    std::size_t c = s + 1;
    while (c < e && c < s + 5 && !copula(toks[c])) ++c;
    if (c >= e || !copula(toks[c]) || c + 1 >= e) continue;
    bool keeps = false;  // "the red one is on top", "the blue one goes first": an order, kept
    for (std::size_t q = s; q < e; ++q) {
      const std::string& w = toks[q];
      keeps = keeps || command_word(w) || w == "top" || w == "bottom" || w == "first" || w == "last" ||
              w == "goes" || w == "go" || w == "should" || w == "must" || w == "needs";
    }
    const std::string& after = toks[c + 1];
    const bool place = after == "on" || after == "in" || after == "at" || after == "next" || after == "beside" ||
                       after == "behind" || after == "near" || after == "by" || after == "over" || after == "to";
    if (keeps || !place) continue;
    drop[p] = any = true;
  }
  if (!any) return std::string(text);
  std::string out;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    if (drop[p]) continue;
    std::string part;
    for (std::size_t q = parts[p].first; q < parts[p].second; ++q) part += (part.empty() ? "" : " ") + toks[q];
    if (part.empty()) continue;
    out += (out.empty() ? "" : " , ") + part;
  }
  return out;
}

}  // namespace mortar::interpret::internal
