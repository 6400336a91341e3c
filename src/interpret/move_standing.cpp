#include "move_standing.hpp"

#include "refine_parse.hpp"
#include "structures.hpp"

namespace mortar::interpret::internal {

namespace {

// "the wall" said as a thing of its own (not "the wall table").
bool wall_noun(const Analysis& a) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    if (a.at(i) == "wall" && !a.in_mention[i] && (a.at(i - 1) == "the" || a.at(i - 1) == "that")) return true;
  }
  return false;
}

}  // namespace

std::optional<Interpretation> move_standing_wall(const Analysis& a) {
  if (!(a.has("move") || a.has_raw("shift") || a.has_raw("slide") || a.has_raw("push"))) return std::nullopt;
  if (!wall_noun(a) || a.has("course") || a.has("layer")) return std::nullopt;
  for (const auto& t : a.ctx->plan_tasks) {
    if (t.op == "WALL") return std::nullopt;  // the planned wall is the one that moves
  }
  // a single course standing is the wall's first course when the words say "wall"
  const auto standing = standing_structures(*a.index);
  const StandingStructure* wall = nullptr;
  for (auto kind : {StandingStructure::Kind::kWall, StandingStructure::Kind::kRow}) {
    int found = 0;
    for (const auto& s : standing) {
      if (s.kind == kind) wall = &s, ++found;
    }
    if (found > 1) return std::nullopt;  // two walls: the usual question asks which
    if (found == 1) break;
  }
  if (!wall) return std::nullopt;
  Interpretation r = parse_refinement(a, "MOVE");
  if (r.kind != Interpretation::Kind::kProgram || !r.readings.empty()) return r;
  auto& prog = r.primitives;
  if (!prog.is_array() || prog.size() != 1 || prog[0].value("op", "") != "MOVE") return r;
  prog[0]["selection"] = {{"by", "objects"}, {"objects", wall->objects}};
  return r;
}

}  // namespace mortar::interpret::internal
