#include "placed_refs.hpp"

#include <algorithm>

#include "lexicon.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

struct RefPhrase {
  std::size_t prep = 0, end = 0;  // the words from the preposition to the end of the reference
  bool beside = false;
  enum class Kind { kPronoun, kStructure, kOrdinal, kEach } kind = Kind::kPronoun;
  std::string which;  // first, last, middle, left, right, front, back
  int index = 0;      // "the second one"
  std::string structure;  // stack, row, … for kStructure
};

bool is_det(const std::string& t) {
  return t == "the" || t == "that" || t == "this" || t == "those" || t == "these";
}

bool is_piece_noun(const std::string& t) {
  static const char* const kNouns[] = {"one", "brick", "bricks", "block", "blocks", "cube", "cubes", "piece",
                                       "pieces", "blk", "brk", "ones", "tile", "tiles", "paver", "pavers"};
  return std::any_of(std::begin(kNouns), std::end(kNouns), [&](const char* n) { return t == n; });
}

// "last", "end", "leftmost", "second" …: which of the placed ones, or "".
std::string ordinal_which(const std::string& t, int& index) {
  if (t == "last" || t == "final" || t == "end" || t == "top" || t == "topmost" || t == "uppermost" || t == "highest")
    return "last";
  if (t == "first" || t == "bottom" || t == "lowest" || t == "1st") return "first";
  if (t == "middle" || t == "centre" || t == "center" || t == "central" || t == "mid") return "middle";
  if (t == "leftmost" || t == "left") return "left";
  if (t == "rightmost" || t == "right") return "right";
  if (t == "frontmost" || t == "front" || t == "foremost") return "front";
  if (t == "backmost" || t == "rearmost" || t == "back") return "back";
  static const char* const kNth[] = {"second", "third", "fourth", "fifth", "sixth"};
  static const char* const kNthShort[] = {"2nd", "3rd", "4th", "5th", "6th"};
  for (int k = 0; k < 5; ++k) {
    if (t == kNth[k] || t == kNthShort[k]) {
      index = k + 2;
      return "";
    }
  }
  return "";
}

// The reference phrase after a placing preposition at `j`, ending where it ends.
std::optional<RefPhrase> read_reference(const std::vector<std::string>& t, std::size_t j, RefPhrase r) {
  auto at = [&](std::size_t k) { return k < t.size() ? t[k] : std::string(); };
  if (at(j) == "it" || at(j) == "them" || (at(j) == "that" && !is_piece_noun(at(j + 1)) && ordinal_which(at(j + 1), r.index).empty()) ||
      ((at(j) == "that" || at(j) == "this") && at(j + 1) == "one")) {
    r.kind = RefPhrase::Kind::kPronoun;
    r.end = j + ((at(j) == "that" || at(j) == "this") && at(j + 1) == "one" ? 2 : 1);
    return r;
  }
  if (at(j) == "each" || at(j) == "every" || (at(j) == "all" && at(j + 1) == "of")) {
    std::size_t k = j + 1;
    if (at(k) == "one") ++k;
    if (at(k) == "of" && (at(k + 1) == "them" || at(k + 1) == "those" || at(k + 1) == "these")) k += 2;
    else if (at(j) == "all") return std::nullopt;
    else if (k == j + 1 && !is_piece_noun(at(k))) return std::nullopt;
    else if (k == j + 1) ++k;  // "each brick"
    r.kind = RefPhrase::Kind::kEach;
    r.end = k;
    return r;
  }
  if (!is_det(at(j))) return std::nullopt;
  ++j;
  if (at(j) == "one" && (at(j + 1) == "on" || at(j + 1) == "at") && at(j + 2) == "the" &&
      (at(j + 3) == "end" || at(j + 3) == "top")) {
    r.kind = RefPhrase::Kind::kOrdinal;  // "the one on the end"
    r.which = "last";
    r.end = j + 4;
    return r;
  }
  if (at(j) == "far" && (at(j + 1) == "left" || at(j + 1) == "right")) ++j;  // "the far left one"
  int index = 0;
  const std::string which = ordinal_which(at(j), index);
  if (!which.empty() || index > 0) {
    std::size_t k = j + 1;
    if (at(k) == "end" || at(k) == "hand") ++k;  // "the left end", "the right hand one"
    if (at(k) == "one" && at(k + 1) == "of" && (at(k + 2) == "them" || at(k + 2) == "those")) k += 3;
    else if (is_piece_noun(at(k))) ++k;
    else if (which == "last" && at(j) == "top" && at(k) == "of") return std::nullopt;  // "the top of the wall"
    // a lone "the left" / "the back" is a side of the table, not one of the placed ones
    if (k == j + 1 && at(j) != "last" && at(j) != "first" && at(j) != "middle" && at(j) != "end" &&
        at(j) != "top" && at(j) != "bottom" && index == 0)
      return std::nullopt;
    r.kind = RefPhrase::Kind::kOrdinal;
    r.which = which;
    r.index = index;
    r.end = k;
    return r;
  }
  static const char* const kStructures[] = {"stack", "tower", "pile", "column", "row", "line", "grid"};
  for (const char* s : kStructures) {
    if (at(j) == s) {
      r.kind = RefPhrase::Kind::kStructure;
      r.structure = s;
      r.end = j + 1;
      return r;
    }
  }
  return std::nullopt;
}

// The first "on / onto / on top of / next to / beside …" followed by a reference.
std::optional<RefPhrase> find_reference(const std::vector<std::string>& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    RefPhrase r;
    r.prep = i;
    std::size_t j = i;
    if (t[i] == "on" && i + 2 < t.size() && t[i + 1] == "top" && t[i + 2] == "of") j = i + 3;
    else if (t[i] == "on" || t[i] == "onto" || t[i] == "atop" || t[i] == "upon") j = i + 1;
    else if (t[i] == "next" && i + 1 < t.size() && t[i + 1] == "to") j = i + 2, r.beside = true;
    else if (t[i] == "beside" || t[i] == "alongside") j = i + 1, r.beside = true;
    else continue;
    if (auto hit = read_reference(t, j, r)) return hit;
  }
  return std::nullopt;
}

bool is_colour_word(const std::string& t) {
  static const char* const kColours[] = {"red", "blue", "green", "yellow", "grey", "gray", "white", "black",
                                         "orange", "purple", "pink", "brown", "violet"};
  return std::any_of(std::begin(kColours), std::end(kColours), [&](const char* c) { return t == c; });
}

// The kind of object the last task placed ("brick"), for "a grey one".
std::string last_type(const Context& ctx, const SceneIndex& index) {
  for (auto h = ctx.history.rbegin(); h != ctx.history.rend(); ++h) {
    if (h->status != "ok" || !h->primitives.is_array()) continue;
    for (auto p = h->primitives.rbegin(); p != h->primitives.rend(); ++p) {
      if (!p->is_object()) continue;
      if (p->contains("object_type")) return (*p)["object_type"].get<std::string>();
      if (p->contains("objects") && (*p)["objects"].is_array() && !(*p)["objects"].empty())
        return index.type_of((*p)["objects"][0].get<std::string>());
    }
  }
  if (!ctx.plan_tasks.empty() && !ctx.plan_tasks.back().objects.empty())
    return index.type_of(ctx.plan_tasks.back().objects.front());
  return index.movable_types().empty() ? std::string() : index.movable_types().front();
}

// "a grey one", "the blue one", "grey", "one": what goes there, said with the kind's noun.
std::vector<std::string> with_type_noun(std::vector<std::string> what, const std::string& type,
                                        const SceneIndex& index) {
  if (type.empty()) return what;
  bool noun = false;
  for (const auto& w : what) noun = noun || (w != "one" && index.is_movable_type(index.type_of_word(w)));
  if (noun) return what;
  for (std::size_t k = 0; k < what.size(); ++k) {
    if (what[k] == "one" || what[k] == "ones") {
      const bool after_word = k > 0 && (is_colour_word(what[k - 1]) || is_det(what[k - 1]) || what[k - 1] == "a" ||
                                        what[k - 1] == "an" || what[k - 1] == "another");
      if (after_word) what[k] = type;
      else what.insert(what.begin() + static_cast<long>(k) + 1, type);
      return what;
    }
  }
  for (std::size_t k = what.size(); k-- > 0;) {
    if (is_colour_word(what[k])) {
      what.insert(what.begin() + static_cast<long>(k) + 1, type);
      return what;
    }
  }
  return what;
}

}  // namespace

bool names_placed_reference(std::string_view text) {
  return find_reference(split_tokens(text)).has_value();
}

std::optional<PlacedRewrite> placed_reference(std::string_view text, const Context& ctx, const SceneIndex& index) {
  if (ctx.plan_tasks.empty()) return std::nullopt;
  const PlannedTask& last = ctx.plan_tasks.back();
  if (last.op != "LINEAR" && last.op != "STACK" && last.op != "GRID" && last.op != "WALL") return std::nullopt;
  const auto t = split_tokens(text);
  const auto hit = find_reference(t);
  if (!hit) return std::nullopt;
  using Kind = RefPhrase::Kind;
  const bool unnamed = last.objects.empty();  // placed by an earlier clause of this sentence
  if ((hit->kind == Kind::kPronoun || hit->kind == Kind::kStructure) && !unnamed) return std::nullopt;
  const bool tower = last.op == "STACK";
  if (last.op == "WALL" && hit->kind != Kind::kOrdinal) return std::nullopt;  // a course on the wall
  if (hit->kind == Kind::kStructure) {
    const bool stack_word = hit->structure == "stack" || hit->structure == "tower" || hit->structure == "pile" ||
                            hit->structure == "column";
    if (stack_word != tower) return std::nullopt;  // "the row" after a stack names something else
  }
  PlacedRewrite out;
  out.beside = hit->beside;
  if (hit->kind == Kind::kEach) {
    if (hit->beside) return std::nullopt;
    int n = static_cast<int>(last.objects.size());
    for (auto h = ctx.history.rbegin(); n == 0 && h != ctx.history.rend(); ++h) {
      if (h->status == "ok" && h->primitives.is_array() && !h->primitives.empty())
        n = h->primitives.back().value("count", 0);
    }
    if (n < 1 || n > 8) return std::nullopt;
    out.each = n;
  } else if (hit->kind == Kind::kOrdinal) {
    if (hit->index > 0) out.ref = {{"index", hit->index}};
    else out.ref = {{"which", hit->which}};
  } else if (tower) {
    out.ref = {{"which", hit->beside ? "first" : "last"}};  // on the top, beside the bottom
  } else if (hit->beside) {
    out.ref = {{"which", "last"}};  // next to the row: after its end
  } else {
    out.question = "Which one of the " + std::string(last.op == "GRID" ? "grid" : "row") +
                   " should it go on: the first, the middle or the last one?";
    return out;
  }
  // the stand-in: the surface the earlier task stands on
  out.stand_in = last.target;
  if (out.stand_in.empty() || index.is_movable_type(index.type_of(out.stand_in))) {
    if (index.supports().empty()) return std::nullopt;
    out.stand_in = index.supports().front();
  }
  std::vector<std::string> what(t.begin(), t.begin() + static_cast<long>(hit->prep));
  for (const auto& w : what) {
    // "and a second stack of 3 next to it": a structure of its own, not one object put there
    const std::string c = canonical(w);
    if (c == "stack" || c == "row" || c == "line" || c == "wall" || c == "grid" || w == "tower" || w == "pile")
      return std::nullopt;
  }
  what = with_type_noun(std::move(what), last_type(ctx, index), index);
  std::size_t v = 0;
  while (v < what.size() && (what[v] == "then" || what[v] == "and" || what[v] == "now" || what[v] == "," ||
                             what[v] == "also" || what[v] == "next"))
    ++v;
  const bool verb = v < what.size() && (canonical(what[v]) == "put" || canonical(what[v]) == "stack" ||
                                        canonical(what[v]) == "move" || canonical(what[v]) == "pick" ||
                                        canonical(what[v]) == "add" || canonical(what[v]) == "build");
  if (!verb) what.insert(what.begin() + static_cast<long>(v), "put");
  for (std::size_t k = 0; k < what.size(); ++k) {
    if (canonical(what[k]) == "add" || canonical(what[k]) == "stack") what[k] = "put";  // one more there
  }
  std::string s;
  for (const auto& w : what) s += (s.empty() ? "" : " ") + w;
  s += " on " + out.stand_in;
  for (std::size_t k = hit->end; k < t.size(); ++k) s += " " + t[k];
  out.text = s;
  return out;
}

Interpretation apply_placed(Interpretation r, const PlacedRewrite& pr, const SceneIndex& index) {
  if (r.kind != Interpretation::Kind::kProgram || r.primitives.size() != 1) return r;
  json p = r.primitives[0];
  if (p.value("op", "") != "PLACE" || p.value("target", "") != pr.stand_in) {
    return clarify("I could not tell what to put there. Say it as, for example, \"put a brick on the last one\".", {});
  }
  p.erase("target");
  p.erase("anchor");
  const char* key = pr.beside ? "next_to_placed" : "on_top_of_placed";
  if (pr.each == 0) {
    p[key] = pr.ref;
    r.primitives = json::array({p});
    return r;
  }
  // one on each: the k-th PLACE goes on the k-th placement, k tasks after it
  if (p.contains("objects") && p["objects"].size() > 1) return r;
  if (p.contains("objects")) {
    // "a grey brick on each of them": any one of that kind and colour each time, not the same one
    const std::string name = p["objects"][0].get<std::string>();
    if (pr.text.find(name) != std::string::npos) return r;  // named: it cannot go on all of them
    const scene::Object* o = index.scene().find(name);
    p.erase("objects");
    p["object_type"] = index.type_of(name);
    if (o && !o->color.empty()) p["filter"] = {{"colour", o->color}};
  }
  json prog = json::array();
  for (int k = 1; k <= pr.each; ++k) {
    json q = p;
    if (!q.contains("objects")) q["count"] = 1;
    q[key] = {{"index", k}, {"back", k}};
    prog.push_back(q);
  }
  r.primitives = prog;
  return r;
}

}  // namespace mortar::interpret::internal
