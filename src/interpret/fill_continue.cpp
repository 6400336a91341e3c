#include "fill_continue.hpp"

#include "mortar/primitives/primitives.hpp"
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
  const bool top_of = pp == "of" && k >= 3 && (a.raw(k - 3) == "top" || a.raw(k - 3) == "end");
  if ((pp == "of" && !top_of) || pp == "behind" || pp == "beside" || pp == "from" || pp == "near" || pp == "against" ||
      pp == "past" || pp == "alongside" || pp == "by")
    return std::nullopt;
  const std::string& r = a.raw(k);
  if (a.at(k) == "wall") return Kind::kWall;
  if (r == "tower" || r == "pile" || r == "column" || (a.at(k) == "stack" && r != "stacks")) return Kind::kTower;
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
// "two more blocks", "every spare block", in the words [b, e).
Amount read_amount(const Analysis& a, std::size_t b, std::size_t e, Kind kind) {
  Amount out;
  for (std::size_t i = b; i < e; ++i) {
    const Word& w = a.w()[i];
    const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
    if (a.raw(i) == "every" || a.raw(i) == "spare" || a.raw(i) == "remaining" || a.has_seq("the rest")) out.every = true;
    if (!is_whole(w)) {
      if ((a.raw(i) == "a" || a.raw(i) == "another") && is_layer_word(a, i + 1, "WALL") && !out.add) out.add = 1;
      continue;
    }
    const int n = static_cast<int>(w.num);
    const bool more_before = pv == "another" || pv == "more" || pv == "extra" || pv == "additional";
    if (pv == "to" || pv == "at" || pv == "till" || pv == "until") out.to = n;
    else if (more_before || a.at(i + 1) == "more" || a.raw(i + 1) == "extra" || a.raw(i + 1) == "additional" ||
             a.has_raw("add"))
      out.add = n;
    else if (kind == Kind::kWall && is_layer_word(a, i + 1, "WALL") && a.raw(i + 1).back() == 's' && !out.add) out.to = n;
    else if (!out.add) out.add = n;
  }
  if (!out.add && !out.to && (a.has_seq("one more") || a.has_raw("another"))) out.add = 1;
  return out;
}

std::string named_source(const Analysis& a, const StandingStructure& s) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.size() != 1 || is_movable(a, m)) continue;
    if (m.names[0] != s.support && !a.index->on_support(s.type, m.names[0]).empty()) return m.names[0];
  }
  return "";
}

std::optional<json> continue_one(const Analysis& a, const StandingStructure& s, std::size_t b, std::size_t e) {
  const Amount am = read_amount(a, b, e, s.kind);
  json p = {{"op", "CONTINUE"}, {"structure", s.objects.front()}, {"object_type", s.type}};
  if (const std::string src = named_source(a, s); !src.empty()) p["source"] = src;
  if (s.kind == Kind::kWall && (a.has_raw("longer") || a.has_raw("wider"))) {
    // "one brick longer": every course grows by that many
    p["add_count"] = am.add ? am.add : 1;
    return p;
  }
  if (s.kind == Kind::kWall) {
    if (am.to) p["to_layers"] = am.to;
    else if (am.add) p["add_layers"] = am.add;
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
  const auto standing = standing_structures(*a.index);
  if (standing.empty()) return std::nullopt;
  if (a.has("second") || a.has_raw("new") || a.has_seq("another wall") || a.has_seq("another tower")) return std::nullopt;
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
  if (refs.empty()) return std::nullopt;
  json prog = json::array();
  for (std::size_t r = 0; r < refs.size(); ++r) {
    // each structure reads the words of its own clause ("a course to the wall and one block to the tower")
    std::size_t b = r == 0 ? 0 : a.find("and", refs[r - 1].at);
    std::size_t e = r + 1 < refs.size() ? a.find("and", refs[r].at) : a.size();
    if (b > refs[r].at) b = r == 0 ? 0 : refs[r - 1].at + 1;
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
