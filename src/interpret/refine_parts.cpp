#include "refine_parts.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

constexpr std::array<std::string_view, 4> kSides = {"left", "right", "front", "back"};
// Nouns that stand for one unit of the arrangement ("the left tower", "the last two bricks").
constexpr std::array<std::string_view, 12> kUnits = {"one",   "ones",  "tower", "towers", "stack", "stacks",
                                                     "pile",  "piles", "column", "columns", "end", "ends"};

bool is_side(std::string_view w) { return std::find(kSides.begin(), kSides.end(), w) != kSides.end(); }
bool is_unit(std::string_view w) { return std::find(kUnits.begin(), kUnits.end(), w) != kUnits.end(); }

bool planned(const Analysis& a) { return a.ctx && !a.ctx->plan_tasks.empty(); }

// A count word at i ("two", "2", "both" is not one), or 0.
int count_at(const Analysis& a, std::size_t i) {
  if (i >= a.size() || !a.w()[i].is_num || a.in_mention[i]) return 0;
  const double n = a.w()[i].num;
  return n >= 1 && n <= 100 && n == static_cast<int>(n) ? static_cast<int>(n) : 0;
}

// A unit noun or the planned objects' own kind ("bricks", "blocks") at i.
bool unit_or_kind(const Analysis& a, std::size_t i) {
  if (i >= a.size()) return false;
  return is_unit(a.raw(i)) || a.index->is_movable_type(a.at(i));
}

json part(const std::string& key, const std::string& value, int count) {
  json j = {{"by", "part"}, {key, value}};
  if (count > 0) j["count"] = count;
  else j["half"] = true;
  return j;
}

// "the left half", "the left one", "the right two", "the back tower", "the left 3 bricks".
std::optional<json> side_first(const Analysis& a, std::size_t i) {
  if (!is_side(a.raw(i)) || i == 0 || a.at(i - 1) != "the") return std::nullopt;
  if (a.raw(i + 1) == "half") return part("side", a.raw(i), 0);
  if (const int n = count_at(a, i + 1); n > 0) {
    if (unit_or_kind(a, i + 2) || i + 2 >= a.size() || a.w()[i + 2].is_num || a.raw(i + 2) == "by") return part("side", a.raw(i), n);
  }
  if (is_unit(a.raw(i + 1)) && a.raw(i + 1) != "end") return part("side", a.raw(i), 1);
  if (a.index->is_movable_type(a.at(i + 1)) && !a.in_mention[i]) return part("side", a.raw(i), 1);
  return std::nullopt;
}

// "the two on the left", "the ones at the back", "the one on the right".
std::optional<json> side_after(const Analysis& a, std::size_t i) {
  if (a.at(i) != "the") return std::nullopt;
  std::size_t k = i + 1;
  int n = count_at(a, k);
  if (n > 0) ++k;
  if (unit_or_kind(a, k)) ++k;
  else if (n == 0) return std::nullopt;
  if (k == i + 1) return std::nullopt;
  if (!(a.at(k) == "on" || a.at(k) == "at") || a.at(k + 1) != "the" || !is_side(a.raw(k + 2))) return std::nullopt;
  if (a.raw(k + 3) == "edge" || a.raw(k + 3) == "of") return std::nullopt;  // "the ones on the left edge of …"
  if (n == 0) n = a.raw(k - 1) == "ones" ? 0 : 1;
  return part("side", a.raw(k + 2), n);
}

// "the last two", "the first one", "the last 3 bricks", "the final brick".
std::optional<json> by_end(const Analysis& a, std::size_t i) {
  const std::string& r = a.raw(i);
  const bool last = r == "last" || r == "final";
  if (!(last || r == "first") || i == 0 || a.at(i - 1) != "the") return std::nullopt;
  const std::string end = last ? "last" : "first";
  if (const int n = count_at(a, i + 1); n > 0) return part("end", end, n);
  if (a.raw(i + 1) == "half") return part("end", end, 0);
  if (a.raw(i + 1) == "one" || a.index->is_movable_type(a.at(i + 1))) return part("end", end, 1);
  return std::nullopt;
}

// "the red one", "the blue ones": the planned objects of that colour.
std::optional<json> colour_one(const Analysis& a, std::size_t i) {
  if (i == 0 || a.at(i - 1) != "the" || !(a.raw(i + 1) == "one" || a.raw(i + 1) == "ones")) return std::nullopt;
  for (const auto& t : a.ctx->plan_tasks) {
    for (const auto& n : t.objects) {
      const auto* o = a.index->scene().find(n);
      if (!o || o->color.empty()) continue;
      std::string c;
      for (char ch : o->color) c.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
      if (c == a.raw(i)) return json{{"by", "colour"}, {"colour", c}};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<json> part_selection(const Analysis& a) {
  if (!planned(a)) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (auto s = side_first(a, i)) return s;
    if (auto s = side_after(a, i)) return s;
    if (auto s = by_end(a, i)) return s;
    if (auto s = colour_one(a, i)) return s;
  }
  return std::nullopt;
}

bool side_names_part(const Analysis& a, std::size_t i) {
  if (!planned(a) || !is_side(a.raw(i))) return false;
  for (std::size_t k = i >= 4 ? i - 4 : 0; k <= i; ++k) {
    const auto s = side_first(a, k) ? side_first(a, k) : side_after(a, k);
    if (!s) continue;
    if (s->value("side", "") == a.raw(i)) return true;
  }
  return false;
}

// "closer to table 2", "away from the pallet", "left relative to table 2", "table 2's left": the
// table is where a shift points or the frame it is measured in, not a new place to build.
bool names_goal_or_frame(const Analysis& a, const Mention& m) {
  std::size_t k = m.begin;
  if (k > 0 && a.at(k - 1) == "the") --k;
  const std::string& p1 = k > 0 ? a.at(k - 1) : a.at(a.size());
  const std::string& p2 = k > 1 ? a.at(k - 2) : a.at(a.size());
  if (p1 == "toward") return true;
  if (p1 == "to" && (p2 == "closer" || p2 == "nearer" || p2 == "relative" || p2 == "respect" || p2 == "according"))
    return true;
  if (p1 == "from" && (p2 == "away" || p2 == "further" || p2 == "seen")) return true;
  return m.end > 0 && a.w()[m.end - 1].possessive;
}

bool names_planned_course(std::string_view text, const Context& ctx) {
  bool structure = false;
  for (const auto& t : ctx.plan_tasks) structure = structure || t.op == "WALL" || t.op == "STACK";
  if (!structure) return false;
  std::string s;
  for (char c : text) s.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  for (std::string_view q : {"top ", "upper ", "uppermost ", "topmost ", "highest "}) {
    for (std::string_view l : {"course", "layer", "row", "tier", "level"}) {
      const std::string phrase = "the " + std::string(q) + std::string(l);
      const auto at = s.find(phrase);
      if (at == std::string::npos) continue;
      // "the top layer of the pallet", "the top course of bricks on …" name the scene
      const std::string rest = s.substr(at + phrase.size());
      for (std::string_view own : {" of the wall", " of the tower", " of the stack", " of it", " of that"}) {
        if (rest.rfind(own, 0) == 0) return true;
      }
      if (rest.rfind("s of", 0) == 0 || rest.rfind(" of", 0) == 0 || rest.rfind(" from", 0) == 0 ||
          rest.rfind(" off", 0) == 0)
        return false;
      return true;
    }
  }
  return false;
}

}  // namespace mortar::interpret::internal
