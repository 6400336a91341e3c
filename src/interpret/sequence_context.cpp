#include "sequence_context.hpp"

#include <algorithm>

#include "lexicon.hpp"
#include "numbers.hpp"
#include "task_parse.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

// The surface the last task primitive of `before` builds on, or "".
std::string last_surface(const nlohmann::json& before, const SceneIndex& index) {
  for (auto p = before.rbegin(); p != before.rend(); ++p) {
    if (!p->is_object()) continue;
    const std::string t = p->value("target", "");
    if (!t.empty() && !index.is_movable_type(index.type_of(t))) return t;
  }
  return "";
}

// Words that start a clause with a count: "two noggins …", "one in the middle", "a grey one …".
bool count_word(const std::string& t) {
  return t == "a" || t == "an" || t == "another" || t == "one" || is_decimal(t) || number_word(t).has_value();
}

// A word that makes the clause a command of its own ("put", "stack", "move", …).
bool verb_word(const std::string& t) {
  const std::string c = canonical(t);
  return c == "put" || c == "pick" || c == "build" || c == "move" || c == "rotate" || c == "align" ||
         c == "undo" || c == "reset" || c == "raise" || c == "lower" || t == "stack" || t == "pile" || t == "line";
}

// Words after a bare count that start a place: "one in the middle", "two at the right end".
bool place_word(const std::string& t) {
  return t == "in" || t == "at" || t == "on" || t == "onto" || t == "next" || t == "beside" || t == "behind" ||
         t == "to" || t == "by" || t == "along" || t == "against" || t == "near";
}

}  // namespace

std::string with_verb_of_before(const std::string& clause, const std::string& before, const SceneIndex& index,
                                const Context& ctx) {
  const auto toks = split_tokens(clause);
  if (toks.size() < 2 || !count_word(toks[0])) return clause;
  if (std::any_of(toks.begin(), toks.end(), verb_word)) return clause;
  const auto prev = split_tokens(before);
  const auto verb = std::find_if(prev.begin(), prev.end(), verb_word);
  // "take …, then two …" says nothing about what the second clause does with them
  if (verb == prev.end() || canonical(*verb) == "pick" || canonical(*verb) == "move") return clause;
  std::string kind;  // the kind of object the clause before named
  if (place_word(toks[1])) {
    const Analysis a = make_analysis(before, index, ctx);
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing) continue;
      const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
      if (index.is_movable_type(t)) {
        kind = t;
        break;
      }
    }
    if (kind.empty()) return clause;
  }
  std::string out = *verb + " " + toks[0];
  if (!kind.empty()) out += " " + kind;
  for (std::size_t i = 1; i < toks.size(); ++i) out += " " + toks[i];
  return out;
}

std::string with_surface_of_before(const std::string& clause, const nlohmann::json& before, const SceneIndex& index,
                                   const Context& ctx) {
  const Analysis a = make_analysis(clause, index, ctx);
  const auto an = find_anchor(a);
  if (!an || an->anchor.find("side") != std::string::npos || has_place_location(a)) return clause;
  bool own = false;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing) continue;
    const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
    if (!index.is_movable_type(t)) return clause;  // a surface of its own
    own = true;
  }
  // "then one in the middle": "one" stands for an object of the kind before
  own = own || a.has_raw("one") || a.has_raw("another");
  const std::string surface = last_surface(before, index);
  if (!own || surface.empty()) return clause;
  std::string out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    out += (out.empty() ? "" : " ") + a.raw(i);
    if (i + 1 == an->end) out += " of " + surface;
  }
  return out;
}

std::optional<std::string> terse_pairs(std::string_view text, const SceneIndex& index, const Context& ctx) {
  const auto toks = split_tokens(text);
  std::vector<std::string> segments;
  std::string cur;
  for (const auto& t : toks) {
    if (t == "," || t == "and" || t == ";" || t == "." || t == "then") {
      if (!cur.empty()) segments.push_back(cur);
      cur.clear();
      continue;
    }
    cur += (cur.empty() ? "" : " ") + t;
  }
  if (!cur.empty()) segments.push_back(cur);
  if (segments.size() < 2 || segments.size() > 6) return std::nullopt;
  for (const auto& seg : segments) {  // words first: most turns are no such pairs
    const auto w = split_tokens(seg);
    if (std::none_of(w.begin(), w.end(), [](const std::string& x) {
          return x == "on" || x == "onto" || x == "next" || x == "beside";
        }))
      return std::nullopt;
  }
  std::string out;
  for (const auto& seg : segments) {
    const Analysis a = make_analysis(seg, index, ctx);
    std::vector<const Mention*> ms;
    for (const auto& m : a.mentions) {
      if (m.kind != Mention::Kind::kPronoun) ms.push_back(&m);
    }
    if (ms.size() != 2 || ms[0]->begin != 0 || ms[1]->end != a.size() || ms[0]->names.size() != 1 ||
        !index.is_movable_type(index.type_of(ms[0]->names[0])))
      return std::nullopt;
    std::string between;
    for (std::size_t k = ms[0]->end; k < ms[1]->begin; ++k) between += (between.empty() ? "" : " ") + a.raw(k);
    if (between != "on" && between != "onto" && between != "on top of" && between != "next to" && between != "beside")
      return std::nullopt;
    out += (out.empty() ? "put " : " . put ") + seg;
  }
  return out;
}

}  // namespace mortar::interpret::internal
