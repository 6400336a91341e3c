#include "deictic.hpp"

#include "refine_parse.hpp"
#include "vague_mover.hpp"

namespace mortar::interpret::internal {

namespace {

// "there"/"here" as the place something goes ("put it there", "over here"), not "is there".
bool points_at_a_place(const Analysis& a, std::size_t i) {
  const std::string& r = a.raw(i);
  if (r != "there" && r != "here") return false;
  const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
  const std::string& nx = a.raw(i + 1);
  if (nx == "is" || nx == "are" || nx == "was" || nx == "were" || nx == "s" || pv == "is" || pv == "are") return false;
  if (pv == "hi" || pv == "hello" || pv == "hey" || pv == "thanks" || pv == "from" || pv == "on") return false;
  return true;
}

bool names_a_place(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.empty()) continue;
    if (!a.index->is_movable_type(a.index->type_of(m.names[0]))) return true;  // a surface
  }
  return find_anchor(a).has_value();
}

bool anything_to_refer_to(const Analysis& a) {
  if (!a.ctx->plan_tasks.empty()) return true;
  for (const auto& t : a.ctx->history) {
    if (t.status == "ok") return true;
  }
  return false;
}

// Words that point back at an earlier action: "same", "again", "repeat", "once more", "another
// one like it", "one more time", "like before".
bool points_back(const Analysis& a) {
  if (a.has("again") || a.has_raw("repeat") || a.has_raw("redo") || a.has_seq("once more") ||
      a.has_seq("one more time") || a.has_seq("like before") || a.has_seq("as before"))
    return true;
  if (a.has_raw("same") && !a.has_seq("same height") && !a.has_seq("same length") && !a.has_seq("same way") &&
      !a.has_seq("same depth") && !a.has_seq("same distance") && !a.has_seq("same level"))
    return true;
  return a.has_seq("like it") || a.has_seq("like that") || a.has_seq("like this") || a.has_seq("of those") ||
         a.has_seq("of these") || a.has_seq("do that") || a.has_seq("do it");
}

// "make it taller", "them wider": a change of size said of a pronoun.
bool resizes_a_pronoun(const Analysis& a) {
  static const char* const kComparatives[] = {"taller", "higher", "longer", "wider", "bigger", "shorter",
                                              "lower", "smaller", "narrower", "deeper", "larger"};
  bool pronoun = false, comparative = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    pronoun = pronoun || r == "it" || r == "them" || r == "that" || r == "this";
    for (const char* c : kComparatives) comparative = comparative || r == c;
  }
  return pronoun && comparative;
}

// A structure word or a movable object said in the turn: it has something of its own to build.
bool names_something_to_build(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.empty()) continue;
    if (a.index->is_movable_type(a.index->type_of(m.names[0])) && !m.type.empty()) return true;
  }
  return false;
}

}  // namespace

std::optional<Interpretation> repeat_with_nothing_before(const Analysis& a) {
  if (!a.ctx || anything_to_refer_to(a)) return std::nullopt;
  if (!points_back(a) && !resizes_a_pronoun(a)) return std::nullopt;
  // "build a wall of 8 bricks on Table A, the same as the drawing" still says all it needs
  bool counts = false;
  for (const auto& w : a.w()) counts = counts || w.is_num;
  if (counts && names_something_to_build(a)) return std::nullopt;
  return clarify("Nothing has been built or planned yet, so there is nothing to do again or change. What should I "
                 "build, and where?",
                 a.index->supports());
}

namespace {

// The surface a turn names ("on Table_B", "on the high table"), or "" when none or several.
std::string named_surface(const Analysis& a) {
  std::string out;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.size() != 1) continue;
    if (a.index->is_movable_type(a.index->type_of(m.names[0]))) return "";  // objects of its own
    if (!out.empty() && out != m.names[0]) return "";
    out = m.names[0];
  }
  return out;
}

// The last task primitive of the accepted turns that built a structure (not a single PLACE).
std::optional<nlohmann::json> last_structure(const Context& ctx) {
  for (auto h = ctx.history.rbegin(); h != ctx.history.rend(); ++h) {
    if (h->status != "ok" || !h->primitives.is_array()) continue;
    for (auto p = h->primitives.rbegin(); p != h->primitives.rend(); ++p) {
      const std::string op = p->is_object() ? p->value("op", "") : "";
      if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK") return *p;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<Interpretation> repeat_on_another_surface(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || !points_back(a) || !detect_refinement(a).empty()) return std::nullopt;
  const std::string where = named_surface(a);
  if (where.empty()) return std::nullopt;
  auto prim = last_structure(*a.ctx);
  if (!prim || prim->value("target", "") == where) return std::nullopt;
  nlohmann::json p = *prim;
  p["target"] = where;
  // the same shape with other objects, laid where it fits on the new surface
  for (const char* k : {"objects", "position", "beside", "anchor", "bottom", "top"}) p.erase(k);
  if (p.value("source", "") == where) p.erase("source");
  return program(nlohmann::json::array({p}), 0.8);
}

bool repeats_on_a_surface(const Analysis& a) { return points_back(a) && !named_surface(a).empty(); }

std::optional<Interpretation> points_at_nothing(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (points_at_a_place(a, i)) return std::nullopt;  // "move that one over here": asked where first
  }
  return vague_mover(a, anything_to_refer_to(a));
}

std::optional<Interpretation> unresolved_pointing(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  const bool verb = a.has("put") || a.has("move") || a.has("pick");
  if (!verb) return vague_mover(a, anything_to_refer_to(a));
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!points_at_a_place(a, i) || names_a_place(a)) continue;
    std::vector<std::string> places = a.index->supports();
    if (places.size() > 4) places.resize(4);
    return clarify("Where is \"" + a.raw(i) + "\"? I cannot see where you point: say the surface or the spot, for "
                   "example " + (places.empty() ? std::string("\"on the table\"") : "\"on " + places[0] + "\"") + ".",
                   places);
  }
  // "move it", "put that one on the bench" with nothing planned or said before
  // (a pronoun after any other noun phrase may point back at it: "take the top layer off the
  // pallet and stack it")
  bool object_named = false, pronoun = false, said_before = false;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) {
      pronoun = pronoun || !said_before;
      continue;
    }
    said_before = true;
    if (!m.names.empty() && a.index->is_movable_type(a.index->type_of(m.names[0]))) object_named = true;
  }
  for (std::size_t i = 0; i < a.size() && pronoun; ++i) {
    const std::string& r = a.raw(i);
    if (r == "it" || r == "them" || r == "that" || r == "they") break;  // nothing before it to point back at
    const std::string& w = a.at(i);
    if (w == "layer" || w == "wall" || w == "row" || w == "grid" || w == "stack" || r == "tower") pronoun = false;
  }
  if (pronoun && !object_named && !anything_to_refer_to(a))
    return clarify("Which object do you mean? Nothing is planned yet, so \"it\" points at nothing.",
                   a.index->movable_types());
  return vague_mover(a, anything_to_refer_to(a));
}

}  // namespace mortar::interpret::internal
