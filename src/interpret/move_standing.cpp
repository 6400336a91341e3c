#include "move_standing.hpp"

#include <algorithm>
#include <cctype>

#include "lexicon.hpp"
#include "refine_parse.hpp"
#include "structures.hpp"
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

using Kind = StandingStructure::Kind;

// The structure noun said as a thing of its own ("the wall", "the whole row", not "the wall
// table"), and which standing kinds it names, the likeliest first.
std::vector<Kind> structure_named(const Analysis& a) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string& before = a.at(i - 1);
    if (a.in_mention[i] || !(before == "the" || before == "that" || before == "this" || before == "whole" ||
                             before == "entire")) continue;
    if (w == "wall") return {Kind::kWall, Kind::kRow};  // one course standing is a wall's first
    if (w == "row" || w == "line") return {Kind::kRow};
  }
  return {};
}

// The plan's own task of that kind is the one that moves.
bool planned_kind(const Analysis& a, Kind kind) {
  for (const auto& t : a.ctx->plan_tasks) {
    if (t.op == "LINEAR" || (kind == Kind::kWall && t.op == "WALL")) return true;
  }
  return false;
}

// "up to the front edge", "to the middle", with no distance: the objects go flush there.
bool aligns(const Analysis& a) {
  const auto an = find_anchor(a);
  if (!an || find_amount(a) || !find_lengths(a.w()).empty()) return false;
  return an->anchor == "center" || an->anchor.find("_edge") != std::string::npos;
}

// The objects that stand on one work table, none of them planned, or nothing.
std::optional<std::vector<std::string>> standing_on_one_table(const Analysis& a, const std::vector<std::string>& names) {
  const auto& scene = a.index->scene();
  std::string table;
  for (const auto& n : names) {
    for (const auto& t : a.ctx->plan_tasks) {
      if (std::find(t.objects.begin(), t.objects.end(), n) != t.objects.end()) return std::nullopt;
    }
    const auto chain = scene.support_chain(n);
    if (chain.empty() || !is_work_surface_kind(lower_case(scene.find(chain.front())->type))) return std::nullopt;
    if (!table.empty() && table != chain.front()) return std::nullopt;
    table = chain.front();
  }
  if (names.size() < 2) return std::nullopt;
  return names;
}

// The kind's objects that stand in one row (any spacing) when that is clear: of the named
// type, or the one row of its table's kinds that has most objects, at least three.
std::optional<std::vector<std::string>> standing_row(const Analysis& a) {
  std::vector<std::string> best;
  bool tie = false;
  for (const auto& type : a.index->movable_types()) {
    auto g = standing_on_one_table(a, a.index->of_type(type));
    if (!g || g->size() < 3) continue;
    if (g->size() == best.size()) tie = true;
    if (g->size() > best.size()) best = *g, tie = false;
  }
  if (best.empty() || tie) return std::nullopt;
  return best;
}

// One standing wall or row of the first kind that has any; nothing when several are alike
// (the usual question then asks which).
std::optional<std::vector<std::string>> named_structure(const Analysis& a, const std::vector<Kind>& kinds) {
  const auto standing = standing_structures(*a.index);
  for (auto kind : kinds) {
    const StandingStructure* one = nullptr;
    int found = 0;
    for (const auto& s : standing) {
      if (s.kind == kind) one = &s, ++found;
    }
    if (found > 1) return std::nullopt;
    if (found == 1) return one->objects;
  }
  // a row laid out with gaps is no course, but still "the row"
  if (std::find(kinds.begin(), kinds.end(), Kind::kRow) != kinds.end()) return standing_row(a);
  return std::nullopt;
}

// "move all the blocks up to the front edge": the kind's objects named, all standing on one
// table, moved as they stand. No pattern word: "move the blocks into a row" lays them anew.
std::optional<std::vector<std::string>> named_group(const Analysis& a) {
  for (const char* pattern : {"row", "line", "grid", "stack", "tower", "wall", "pile", "column", "course"}) {
    if (a.has(pattern)) return std::nullopt;
  }
  if (!aligns(a)) return std::nullopt;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kType && a.index->is_movable_type(m.type) && m.count == 0 && m.plural)
      return standing_on_one_table(a, m.names);
  }
  return std::nullopt;
}

}  // namespace

std::optional<Interpretation> move_standing_wall(const Analysis& a) {
  if (!(a.has("move") || a.has_raw("shift") || a.has_raw("slide") || a.has_raw("push"))) return std::nullopt;
  if (a.has("course") || a.has("layer")) return std::nullopt;
  const auto kinds = structure_named(a);
  std::optional<std::vector<std::string>> objects;
  if (!kinds.empty()) {
    if (planned_kind(a, kinds.front())) return std::nullopt;
    objects = named_structure(a, kinds);
  } else {
    objects = named_group(a);
  }
  if (!objects) return std::nullopt;
  const char* op = aligns(a) ? "ALIGN" : "MOVE";
  Interpretation r = parse_refinement(a, op);
  if (r.kind != Interpretation::Kind::kProgram || !r.readings.empty()) return r;
  auto& prog = r.primitives;
  if (!prog.is_array() || prog.size() != 1 || prog[0].value("op", "") != op) return r;
  prog[0]["selection"] = {{"by", "objects"}, {"objects", *objects}};
  return r;
}

}  // namespace mortar::interpret::internal
