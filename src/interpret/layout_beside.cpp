#include "layout_beside.hpp"

#include "structures.hpp"

namespace mortar::interpret::internal {

namespace {

struct SidePhrase {
  std::string side;   // left, right, forward (behind), backward (in front)
  std::size_t after;  // the first word after the phrase
};

// "to the right of", "left of", "behind", "in front of".
std::optional<SidePhrase> side_phrase(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if ((r == "left" || r == "right") && a.raw(i + 1) == "of") return SidePhrase{r, i + 2};
    if (r == "behind") return SidePhrase{"forward", i + 1};
    if (r == "front" && i > 0 && a.raw(i - 1) == "in" && a.raw(i + 1) == "of") return SidePhrase{"backward", i + 2};
  }
  return std::nullopt;
}

// The words after the side phrase name a structure that stands: "the wall", "the one that's
// there", "the existing one", "the old tower"; the noun, or "" for "one".
std::optional<std::string> standing_noun(const Analysis& a, std::size_t from) {
  for (std::size_t k = from; k < from + 4 && k < a.size(); ++k) {
    const std::string& w = a.at(k);
    if (w == "wall" || w == "stack" || w == "row" || w == "line" || w == "column") return w;
    if (a.raw(k) == "one" && k > from) return std::string();
    if (a.in_mention[k]) return std::nullopt;  // "right of the red brick": an object, not a structure
  }
  return std::nullopt;
}

bool kind_fits(StandingStructure::Kind k, const std::string& noun) {
  if (noun.empty()) return true;
  if (noun == "wall") return k == StandingStructure::Kind::kWall;
  if (noun == "stack" || noun == "column") return k == StandingStructure::Kind::kTower;
  return k == StandingStructure::Kind::kRow;
}

}  // namespace

void place_by_standing(const TaskFrame& f, Interpretation& r) {
  if (r.kind != Interpretation::Kind::kProgram || r.primitives.size() != 1) return;
  auto& p = r.primitives[0];
  const std::string op = p.value("op", "");
  if (op != "WALL" && op != "GRID" && op != "LINEAR" && op != "STACK") return;
  if (p.contains("beside") || p.contains("position") || p.value("anchor", "center") != "center") return;
  const auto phrase = side_phrase(f.a);
  if (!phrase) return;
  const auto noun = standing_noun(f.a, phrase->after);
  if (!noun) return;
  const std::string target = p.value("target", "");
  for (const auto& s : standing_structures(*f.a.index)) {
    if (s.support != target || !kind_fits(s.kind, *noun) || s.objects.empty()) continue;
    p.erase("anchor");
    p["beside"] = {{"object", s.objects.front()}, {"side", phrase->side}};
    return;
  }
}

}  // namespace mortar::interpret::internal
