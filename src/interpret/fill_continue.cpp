#include "fill_continue.hpp"

#include <algorithm>
#include <cmath>

#include "mortar/primitives/primitives.hpp"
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

// The kind a structure noun at word k names, with a definite determiner before it.
std::optional<Kind> named_structure(const Analysis& a, std::size_t k) {
  if (k == 0) return std::nullopt;
  for (const auto& m : a.mentions) {  // "the wall table" is a table
    if (m.kind != Mention::Kind::kPronoun && k >= m.begin && k < m.end) return std::nullopt;
  }
  const std::string& pv = a.raw(k - 1);
  const bool definite = pv == "the" || pv == "that" || pv == "this" || pv == "our" || pv == "existing" || pv == "your";
  if (!definite) return std::nullopt;
  // "clear of the wall", "behind the tower": a place beside it, not the structure to build on
  const std::string& pp = k >= 2 ? a.raw(k - 2) : a.raw(a.size());
  // "the top of the wall", "the top course of the wall": the wall itself
  const bool top_of = pp == "of" && k >= 3 &&
                      (a.raw(k - 3) == "top" || a.raw(k - 3) == "end" || is_layer_word(a, k - 3, "WALL"));
  if ((pp == "of" && !top_of) || pp == "behind" || pp == "beside" || pp == "from" || pp == "near" || pp == "against" ||
      pp == "past" || pp == "alongside" || pp == "by")
    return std::nullopt;
  const std::string& r = a.raw(k);
  if (a.at(k) == "wall") return Kind::kWall;
  if (r == "tower" || r == "pile" || a.at(k) == "column" || (a.at(k) == "stack" && r != "stacks")) return Kind::kTower;
  if (a.at(k) == "row" || a.at(k) == "line") return Kind::kRow;
  return std::nullopt;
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
    const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
    if (a.raw(i) == "every" || a.raw(i) == "all" || a.raw(i) == "spare" || a.raw(i) == "remaining" || a.has_seq("the rest"))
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

// "a brick on each end of the wall": both ends of every course, which a continuation cannot
// lay (it grows a wall at its far end): ask, saying what can be done.
bool both_ends(const Analysis& a) {
  return a.has_seq("each end") || a.has_seq("both ends") || a.has_seq("either end") || a.has_seq("each side of the wall");
}

std::optional<json> continue_one(const Analysis& a, const StandingStructure& s, std::size_t b, std::size_t e) {
  if (auto p = by_height(a, s, b, e)) return p;
  const Amount am = read_amount(a, b, e, s.kind);
  json p = {{"op", "CONTINUE"}, {"structure", s.objects.front()}, {"object_type", s.type}};
  if (const std::string src = named_source(a, s); !src.empty()) p["source"] = src;
  if (const std::string c = colour_said(a); !c.empty()) p["filter"] = {{"colour", c}};  // "in yellow"
  if (s.kind == Kind::kWall && (a.has_raw("longer") || a.has_raw("wider"))) {
    // "one brick longer": every course grows by that many
    p["add_count"] = am.add ? am.add : 1;
    return p;
  }
  if (s.kind == Kind::kWall) {
    if (am.to) p["to_layers"] = am.to;
    else if (am.add) p["add_layers"] = am.add;
    else if (s.top_short > 0 && s.layers >= 2) p["to_layers"] = s.layers;  // "finish the wall": its short top course
    else return std::nullopt;
  } else {
    if (am.to) p["to_count"] = am.to;
    else if (am.add) p["add_count"] = am.add;
    else if (am.every && spare_count(a, s) > 0) p["add_count"] = spare_count(a, s);
    else return std::nullopt;
  }
  return p;
}

}  // namespace

std::optional<Interpretation> continue_standing(const Analysis& a) {
  if (!schema_has_continue()) return std::nullopt;
  return read_continue(a);
}

std::optional<Interpretation> read_continue(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  auto standing = standing_structures(*a.index);
  if (standing.empty()) return std::nullopt;
  // "a course on the wall": one course standing is the wall's first, not a row
  bool wall_said = false;
  for (std::size_t k = 1; k < a.size(); ++k) wall_said = wall_said || named_structure(a, k) == Kind::kWall;
  for (auto& s : standing) {
    if (wall_said && s.kind == Kind::kRow) s.kind = Kind::kWall;
  }
  if ((a.has("second") && !second_course(a)) || a.has_raw("new") || a.has_seq("another wall") || a.has_seq("another tower")) return std::nullopt;
  if (a.has_raw("shorter") || a.has_raw("narrower") || a.has_raw("lower")) return std::nullopt;
  struct Ref { const StandingStructure* s; std::size_t at; };
  std::vector<Ref> refs;
  for (std::size_t k = 1; k < a.size(); ++k) {
    const auto kind = named_structure(a, k);
    if (!kind || planned(a, *kind)) continue;
    for (const auto& s : standing) {
      const bool same = s.kind == *kind || (*kind == Kind::kRow && s.kind == Kind::kWall);
      if (same && (refs.empty() || refs.back().s != &s)) refs.push_back({&s, k});
      if (same) break;
    }
  }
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
    if (refs.size() == 1 && refs[r].s->kind == Kind::kWall && both_ends(a)) {
      const int n = refs[r].s->layers;
      return clarify("I can lengthen the wall at one end only, in every course. Should I add a " + refs[r].s->type +
                         " to the right end of each of its " + std::to_string(n) + " course" + (n == 1 ? "" : "s") +
                         ", or two more " + plural(refs[r].s->type) + " there?",
                     {"one brick longer", "two bricks longer"});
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
    auto p = continue_one(a, *refs[r].s, b, e);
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
