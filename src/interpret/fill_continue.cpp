#include "fill_continue.hpp"

#include <algorithm>
#include <cmath>

#include "mortar/primitives/primitives.hpp"
#include "continue_end.hpp"
#include "numbers.hpp"
#include "repeat_beside.hpp"
#include "sizes.hpp"
#include "structures.hpp"
#include "task_frame.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;
using Kind = StandingStructure::Kind;

namespace {

bool schema_has_continue() {
  const auto& s = primitives::schema();
  return s.contains("$defs") && s["$defs"].contains("CONTINUE");
}

// "Wall one brick longer", "tower two more": a structure noun first, as a note to the crew.
std::optional<Kind> terse_structure(const Analysis& a) {
  if (a.size() < 2 || !(a.w()[1].is_num || a.raw(1) == "one" || a.raw(1) == "a" || a.raw(1) == "another")) return std::nullopt;
  if (a.at(0) == "wall") return Kind::kWall;
  if (a.raw(0) == "tower" || a.at(0) == "column") return Kind::kTower;
  if (a.at(0) == "row") return Kind::kRow;
  return std::nullopt;
}

// The kind a structure noun at word k names, with a definite determiner before it.
std::optional<Kind> named_structure(const Analysis& a, std::size_t k) {
  if (k == 0) return terse_structure(a);
  for (const auto& m : a.mentions) {  // "the wall table" is a table
    if (m.kind != Mention::Kind::kPronoun && k >= m.begin && k < m.end) return std::nullopt;
  }
  // "the post tower", "the brick wall": the kind it is made of between the determiner and the noun
  const bool kind_between = k >= 2 && !a.index->type_of_word(a.at(k - 1)).empty();
  const std::size_t d = kind_between ? k - 1 : k;
  const std::string& pv = a.raw(d - 1);
  const bool definite = pv == "the" || pv == "that" || pv == "this" || pv == "our" || pv == "existing" ||
                        pv == "your" || pv == "old";
  if (!definite) return std::nullopt;
  // "clear of the wall", "behind the tower": a place beside it, not the structure to build on
  const std::string& pp = d >= 2 ? a.raw(d - 2) : a.raw(a.size());
  // "the top of the wall", "the top course of the wall": the wall itself
  const bool top_of = pp == "of" && d >= 3 &&
                      (a.raw(d - 3) == "top" || a.raw(d - 3) == "end" || a.raw(d - 3) == "ends" ||
                                   a.raw(d - 3) == "sides" || is_layer_word(a, d - 3, "WALL"));
  if ((pp == "of" && !top_of) || pp == "behind" || pp == "beside" || pp == "from" || pp == "near" || pp == "against" ||
      pp == "past" || pp == "alongside" || pp == "by")
    return std::nullopt;
  const std::string& r = a.raw(k);
  if (a.at(k) == "wall") return Kind::kWall;
  if (r == "tower" || r == "pile" || a.at(k) == "column" || (a.at(k) == "stack" && r != "stacks")) return Kind::kTower;
  if (a.at(k) == "row" || a.at(k) == "line") return Kind::kRow;
  return std::nullopt;
}

// Whether the words name objects of `type` ("pavers", "a brick").
bool type_said(const Analysis& a, const std::string& type) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.index->type_of_word(a.at(i)) == type) return true;
  }
  return false;
}

// The standing structure a noun of `kind` at word k means: one of that kind before a wall
// for "the row"; one made of the kind said before the noun ("the paver row") or elsewhere in
// the words ("add a paver to the row") before another.
const StandingStructure* structure_meant(const Analysis& a, const std::vector<StandingStructure>& standing, Kind kind,
                                         std::size_t k) {
  const StandingStructure* best = nullptr;
  int best_score = -1;
  const std::string before = k >= 1 ? a.index->type_of_word(a.at(k - 1)) : "";
  for (const auto& s : standing) {
    if (s.kind != kind && !(kind == Kind::kRow && s.kind == Kind::kWall)) continue;
    const int score = (s.kind == kind ? 2 : 0) + (before == s.type ? 4 : 0) + (type_said(a, s.type) ? 1 : 0);
    if (score > best_score) best = &s, best_score = score;
  }
  return best;
}

bool planned(const Analysis& a, Kind k) {
  for (const auto& t : a.ctx->plan_tasks) {
    if ((k == Kind::kWall && t.op == "WALL") || (k == Kind::kTower && t.op == "STACK") ||
        (k == Kind::kRow && (t.op == "LINEAR" || t.op == "WALL")))
      return true;
  }
  return false;
}

// Free objects of `type` on supplies other than the structure's table.
int spare_count(const Analysis& a, const StandingStructure& s) {
  int n = 0;
  for (const auto& sup : a.index->sources_of(s.type)) {
    if (sup != s.support) n += static_cast<int>(a.index->on_support(s.type, sup).size());
  }
  return n;
}

struct Amount {
  int add = 0, to = 0;
  bool every = false;
};

// "one more course", "a course", "four more courses", "up to five", "at four courses",
// "a second course": the wall's next course, not a second wall.
bool second_course(const Analysis& a) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a.raw(i) == "second" && is_layer_word(a, i + 1, "WALL")) return true;
  }
  return false;
}

// The number of "table 1", "the wall on bench 2": part of a surface's name, not an amount.
bool in_surface_name(const Analysis& a, std::size_t i) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1 && !is_movable(a, m) && i > m.begin && i < m.end)
      return true;
  }
  return false;
}

// "put 2 bricks on top of the wall": a count of the wall's own objects, fewer than a course, on
// its top course: each one on a top-course object, from the first. 0 when not said so.
int objects_on_top(const Analysis& a, const StandingStructure& s, std::size_t b, std::size_t e) {
  if (!a.has_seq("on top") && !a.has_seq("on the top")) return 0;
  for (std::size_t i = b; i + 1 < e; ++i) {
    const Word& w = a.w()[i];
    if (!is_whole(w) || in_surface_name(a, i)) continue;
    if (a.at(i + 1) != s.type && a.raw(i + 1) != plural(s.type)) return 0;
    const int n = static_cast<int>(w.num);
    return n >= 1 && n < s.per_layer ? n : 0;
  }
  return 0;
}

// "two more blocks", "every spare block", in the words [b, e).
Amount read_amount(const Analysis& a, std::size_t b, std::size_t e, Kind kind) {
  Amount out;
  const auto lengths = find_lengths(a.w());
  for (std::size_t i = b; i < e; ++i) {
    const Word& w = a.w()[i];
    bool in_length = false;  // "by 24 cm" is a height, read by continue_one
    for (const auto& l : lengths) in_length = in_length || (i >= l.begin && i < l.end);
    if (in_length || in_surface_name(a, i)) continue;
    // "the row of three pavers", "the wall of two courses": what stands, not what to add
    if (i >= 2 && a.raw(i - 1) == "of" && named_structure(a, i - 2)) continue;
    const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
    if (a.raw(i) == "every" || a.raw(i) == "all" || a.raw(i) == "spare" || a.raw(i) == "remaining" ||
        a.has_seq("the rest") || a.has_seq("as many"))
      out.every = true;
    if (!is_whole(w)) {
      if ((a.raw(i) == "a" || a.at(i) == "another") && is_layer_word(a, i + 1, "WALL") && !out.add) out.add = 1;
      // "a third course": the wall that many courses high
      if (const auto nth = ordinal_word(a.raw(i)); nth && *nth > 1 && kind == Kind::kWall && is_layer_word(a, i + 1, "WALL"))
        out.to = *nth;
      continue;
    }
    const int n = static_cast<int>(w.num);
    const bool more_before = (i > 0 && a.at(i - 1) == "another") || pv == "more" || pv == "extra" || pv == "additional";
    if (pv == "to" || pv == "at" || pv == "till" || pv == "until") out.to = n;
    else if (more_before || a.at(i + 1) == "more" || a.raw(i + 1) == "extra" || a.raw(i + 1) == "additional" ||
             a.has_raw("add"))
      out.add = n;
    else if (kind == Kind::kWall && is_layer_word(a, i + 1, "WALL") && a.raw(i + 1).back() == 's' && !out.add) out.to = n;
    else if (!out.add) out.add = n;
  }
  for (std::size_t i = b; i < e && !out.add && !out.to; ++i) {
    // "one more", "another" in this clause ("one more block on the tower and finish the wall")
    if (a.at(i) == "another" || (a.raw(i) == "one" && a.raw(i + 1) == "more")) out.add = 1;
    // "a block on the tower": one of them
    const std::string t = a.index->type_of_word(a.at(i + 1));
    if (kind != Kind::kWall && (a.raw(i) == "a" || a.raw(i) == "an") && !t.empty() && a.index->is_movable_type(t))
      out.add = 1;
  }
  return out;
}

std::string named_source(const Analysis& a, const StandingStructure& s) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.size() != 1 || is_movable(a, m)) continue;
    if (m.names[0] != s.support && !a.index->on_support(s.type, m.names[0]).empty()) return m.names[0];
  }
  return "";
}

// "raise the tower by 24 cm" (objects to add, by their height), "bring it up to 90 cm".
std::optional<json> by_height(const Analysis& a, const StandingStructure& s, std::size_t b, std::size_t e) {
  const auto* o = a.index->scene().find(s.objects.front());
  if (!o) return std::nullopt;
  for (const auto& l : find_lengths(a.w())) {
    if (l.begin < b || l.end > e || l.metres <= 0) continue;
    json p = {{"op", "CONTINUE"}, {"structure", s.objects.front()}, {"object_type", s.type}};
    const std::string& pv = l.begin > 0 ? a.raw(l.begin - 1) : a.raw(a.size());
    if (pv == "to" || pv == "at" || pv == "till" || pv == "until") {
      p["to_height_m"] = l.metres;
      return p;
    }
    const double h = o->size.z();
    const int n = static_cast<int>(std::lround(l.metres / h));
    if (n < 1 || std::abs(n * h - l.metres) > 0.25 * h) return std::nullopt;
    p[s.kind == Kind::kWall ? "add_layers" : "add_count"] = n;
    return p;
  }
  return std::nullopt;
}

// "add the black block and the red block to the tower", "top it off with the navy one": the
// named objects go on the top, one on another, in the order said; one said to go "on top" last.
std::optional<Interpretation> named_on_tower(const Analysis& a, const StandingStructure& s, std::size_t b,
                                             std::size_t e) {
  std::vector<std::string> names;
  std::string top;
  for (const auto& m : a.mentions) {
    if (m.begin < b || m.end > e || m.kind == Mention::Kind::kPronoun || !is_movable(a, m)) continue;
    const std::string& pv = m.begin > 0 ? a.raw(m.begin - 1) : a.raw(a.size());
    const std::string& pv2 = m.begin > 1 ? a.raw(m.begin - 2) : a.raw(a.size());
    if (pv == "except" || pv == "but" || pv == "bar" || pv == "excluding" || pv == "save" || pv == "not" ||
        (pv == "from" && pv2 == "apart") || (pv == "than" && pv2 == "other"))
      continue;  // "all but the pink one": the one that stays
    if (m.plural && m.kind == Mention::Kind::kType) return std::nullopt;  // "all the blocks": a count
    if (m.kind == Mention::Kind::kMissing) {
      if (m.choices.empty()) return std::nullopt;
      return clarify("I have no " + m.missing + ". Do you mean " + or_list(m.choices) + "?", m.choices);
    }
    if (m.names.size() != 1 || std::find(s.objects.begin(), s.objects.end(), m.names[0]) != s.objects.end()) {
      if (m.names.size() > 1 && (m.by_name || m.kind == Mention::Kind::kObject)) {
        for (const auto& n : m.names) {
          if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
        }
      }
      continue;
    }
    if (std::find(names.begin(), names.end(), m.names[0]) == names.end()) names.push_back(m.names[0]);
    if (a.raw(m.end) == "on" && a.raw(m.end + 1) == "top" && a.raw(m.end + 2) != "of") top = m.names[0];
    if (a.raw(m.end) == "last" || (m.begin >= 1 && a.raw(m.begin - 1) == "last")) top = m.names[0];
  }
  if (names.empty()) return std::nullopt;
  if (!top.empty()) {
    names.erase(std::find(names.begin(), names.end(), top));
    names.push_back(top);
  }
  json prog = json::array();
  std::string below = s.objects.back();
  for (const auto& n : names) {
    prog.push_back({{"op", "PLACE"}, {"objects", json::array({n})}, {"on_top_of", below}});
    below = n;
  }
  return program(prog, 0.8 - 0.06 * a.s.corrections);
}

// `narrated` is set when the clause only says what stands ("the lads got it to three courses",
// "the tower's at three blocks"): a size it has already, with no top course left short.
std::optional<json> continue_one(const Analysis& a, const StandingStructure& s, std::size_t b, std::size_t e,
                                 bool& narrated) {
  if (auto p = by_height(a, s, b, e)) return p;
  Amount am = read_amount(a, b, e, s.kind);
  const int have = s.kind == Kind::kWall ? s.layers : s.kind == Kind::kTower ? static_cast<int>(s.objects.size())
                                                                             : s.per_layer;
  if (am.to == have && s.top_short == 0) am.to = 0, narrated = true;
  json p = {{"op", "CONTINUE"}, {"structure", s.objects.front()}, {"object_type", s.type}};
  if (const std::string src = named_source(a, s); !src.empty()) p["source"] = src;
  if (const std::string c = colour_said(a); !c.empty()) p["filter"] = {{"colour", c}};  // "in yellow"
  const std::string end = s.kind == Kind::kTower ? "" : continue_end_said(a, b, e);
  if (s.kind == Kind::kWall && (a.has_raw("longer") || a.has_raw("wider") || !end.empty())) {
    // "one brick longer", "a brick at each end": every course grows by that many
    p["add_count"] = am.add ? am.add : 1;
    if (!end.empty()) p["end"] = end;
    return p;
  }
  const int spare = spare_count(a, s);
  if (s.kind == Kind::kWall) {
    if (am.to) p["to_layers"] = am.to;
    else if (am.add) p["add_layers"] = am.add;
    else if (s.top_short > 0 && s.layers >= 2) p["to_layers"] = s.layers;  // "finish the wall": its short top course
    else if (am.every && spare >= s.per_layer && s.per_layer > 0) p["add_layers"] = spare / s.per_layer;  // "as many as the spares allow"
    else return std::nullopt;
  } else {
    if (am.to) p["to_count"] = am.to;
    else if (am.add) p["add_count"] = am.add;
    else if (am.every && spare > 0) p["add_count"] = spare;
    else return std::nullopt;
    if (!end.empty() && p.contains("add_count")) p["end"] = end;
  }
  return p;
}

struct Ref {
  const StandingStructure* s;
  std::size_t at;
};

// "one more post on the pier", "add one post to the plinth": a surface that carries a standing
// tower or row of the kind said, named as where more go, is that structure (kept in word order).
void add_surface_refs(const Analysis& a, const std::vector<StandingStructure>& standing, std::vector<Ref>& refs) {
  const bool more = a.has_raw("more") || a.has("another") || a.has_raw("extra") || a.has_raw("add");
  if (!more || planned(a, Kind::kTower) || planned(a, Kind::kRow)) return;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& w = a.at(k);  // "add a tower on the pier": a new one, not this one
    const bool noun = w == "wall" || w == "tower" || w == "row" || w == "stack" || w == "column" || w == "pile";
    if (noun && !named_structure(a, k)) return;
  }
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kObject || m.names.size() != 1 || is_movable(a, m) || m.begin < 1) continue;
    const std::string& pv = a.raw(m.begin - 1) == "the" && m.begin >= 2 ? a.raw(m.begin - 2) : a.raw(m.begin - 1);
    if (pv != "on" && pv != "onto" && pv != "to") continue;
    for (const auto& s : standing) {
      if (s.support != m.names[0] || s.kind == Kind::kWall || !type_said(a, s.type)) continue;
      const bool known = std::any_of(refs.begin(), refs.end(), [&](const Ref& r) { return r.s == &s; });
      if (!known) refs.push_back({&s, m.begin});
    }
  }
  std::stable_sort(refs.begin(), refs.end(), [](const Ref& x, const Ref& y) { return x.at < y.at; });
}

// "put on as many courses as the spares make", "two more courses": courses with no wall named
// are the one wall that stands, when the words name no other place and no new structure.
void add_lone_wall(const Analysis& a, const std::vector<StandingStructure>& standing, std::vector<Ref>& refs) {
  const bool more = a.has_raw("more") || a.has("another") || a.has_raw("extra") || a.has_seq("as many");
  if (!more || planned(a, Kind::kWall)) return;
  const StandingStructure* wall = nullptr;
  for (const auto& s : standing) {
    if (s.kind != Kind::kWall) continue;
    if (wall) return;  // two walls: which one is for the words to say
    wall = &s;
  }
  if (!wall) return;
  std::size_t at = a.size();
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& w = a.at(k);
    if (w == "wall" || w == "tower" || w == "row" || w == "stack" || w == "grid" || w == "pile") return;
    if (is_layer_word(a, k, "WALL") && at == a.size()) at = k;
  }
  if (at == a.size()) return;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && !is_movable(a, m) && (m.names.size() != 1 || m.names[0] != wall->support)) return;
  }
  refs.push_back({wall, at});
}

}  // namespace

std::optional<Interpretation> continue_standing(const Analysis& a) {
  if (!schema_has_continue()) return std::nullopt;
  return read_continue(a);
}

std::optional<Interpretation> read_continue(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  // "take every other block in the row": a selection from it, not more on it
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a.raw(i) == "every" && (a.raw(i + 1) == "other" || a.raw(i + 1) == "second")) return std::nullopt;
  }
  if (a.has_raw("alternate")) return std::nullopt;
  // a row laid with gaps is read as one only where its ends are spoken of ("one more on the
  // left end", "extend the row"): elsewhere loose objects in a line stay loose objects
  const bool ends_said = !continue_end_said(a, 0, a.size()).empty() || a.has_raw("extend") || a.has_raw("longer");
  auto standing = standing_structures(*a.index, ends_said);
  if (standing.empty()) return std::nullopt;
  // "a course on the wall": one course standing is the wall's first, not a row
  bool wall_said = false;
  for (std::size_t k = 0; k < a.size(); ++k) wall_said = wall_said || named_structure(a, k) == Kind::kWall;
  for (auto& s : standing) {
    if (wall_said && s.kind == Kind::kRow) s.kind = Kind::kWall;
  }
  if ((a.has("second") && !second_course(a)) || a.has_raw("new") || a.has_seq("another wall") || a.has_seq("another tower")) return std::nullopt;
  if (a.has_raw("shorter") || a.has_raw("narrower") || a.has_raw("lower")) return std::nullopt;
  std::vector<Ref> refs;
  for (std::size_t k = 0; k < a.size(); ++k) {
    const auto kind = named_structure(a, k);
    if (!kind || planned(a, *kind)) continue;
    const StandingStructure* s = structure_meant(a, standing, *kind, k);
    if (s && (refs.empty() || refs.back().s != s)) refs.push_back({s, k});
  }
  add_surface_refs(a, standing, refs);
  if (refs.empty()) add_lone_wall(a, standing, refs);
  // "one more course, and once that's done, a block on the tower": courses are the wall's
  const StandingStructure* wall = nullptr;
  int walls = 0;
  for (const auto& s : standing) {
    if (s.kind == Kind::kWall) wall = &s, ++walls;
  }
  const bool wall_named = std::any_of(refs.begin(), refs.end(), [](const Ref& r) { return r.s->kind == Kind::kWall; });
  if (walls == 1 && !wall_named && !refs.empty() && !planned(a, Kind::kWall)) {
    for (std::size_t k = 0; k < a.size(); ++k) {
      if (a.at(k) != "layer" || k >= refs.front().at) continue;
      refs.insert(refs.begin(), Ref{wall, k});
      break;
    }
  }
  if (refs.empty()) return std::nullopt;
  // a clause ends at "and", "then", a comma or a full stop
  auto boundary = [&](std::size_t from) {
    for (std::size_t k = from; k < a.size(); ++k) {
      const std::string& w = a.raw(k);
      if (w == "and" || w == "then" || w == "," || w == "." || w == ";") return k;
    }
    return a.size();
  };
  json prog = json::array();
  for (std::size_t r = 0; r < refs.size(); ++r) {
    // each structure reads the words of its own clause ("a course to the wall and one block to the tower")
    std::size_t b = r == 0 ? 0 : boundary(refs[r - 1].at);
    std::size_t e = r + 1 < refs.size() ? boundary(refs[r].at) : a.size();
    if (b > refs[r].at) b = r == 0 ? 0 : refs[r - 1].at + 1;
    if (refs.size() == 1 && refs[r].s->kind == Kind::kTower) {
      if (auto named = named_on_tower(a, *refs[r].s, b, e)) return named;
    }
    if (const int n = refs.size() == 1 && refs[r].s->kind == Kind::kWall ? objects_on_top(a, *refs[r].s, b, e) : 0) {
      const auto& st = *refs[r].s;
      json prog_top = json::array();
      const std::size_t first_top = st.objects.size() - static_cast<std::size_t>(st.per_layer);
      for (int k = 0; k < n; ++k) {
        json q = {{"op", "PLACE"}, {"object_type", st.type}, {"count", 1},
                  {"on_top_of", st.objects[first_top + static_cast<std::size_t>(k)]}};
        if (const std::string src = named_source(a, st); !src.empty()) q["source"] = src;
        prog_top.push_back(q);
      }
      return program(prog_top, 0.8 - 0.06 * a.s.corrections);
    }
    bool narrated = false;
    auto p = continue_one(a, *refs[r].s, b, e, narrated);
    if (!p && narrated && (r + 1 < refs.size() || !prog.empty())) continue;  // "it's at three courses": what stands
    if (!p) {
      const std::string noun = structure_noun(refs[r].s->kind);
      return clarify(refs[r].s->kind == Kind::kWall ? "How many courses high should the wall be? It has " +
                                                          std::to_string(refs[r].s->layers) + " now."
                                                    : "How many more should go on the " + noun + "? It is " +
                                                          std::to_string(refs[r].s->objects.size()) + " high now.",
                     refs[r].s->kind == Kind::kWall ? std::vector<std::string>{"one more course", "two more courses"}
                                                    : std::vector<std::string>{"one more", "two more"});
    }
    prog.push_back(*p);
  }
  return program(prog, 0.85 - 0.06 * a.s.corrections);
}

}  // namespace mortar::interpret::internal
