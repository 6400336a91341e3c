#include "fill_towers.hpp"

#include <array>

#include "fill_order.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

bool tower_noun(const std::string& w) {
  return w == "towers" || w == "stacks" || w == "piles" || w == "columns" || w == "tower" || w == "stack" ||
         w == "pile" || w == "column";
}

int whole(const Analysis& a, std::size_t i) {
  if (i >= a.size() || !a.w()[i].is_num || a.in_mention[i]) return 0;
  const double n = a.w()[i].num;
  return n >= 1 && n <= 50 && n == static_cast<int>(n) ? static_cast<int>(n) : 0;
}

// How many in each tower: "of three", "of 3 blocks", "3 high", "three each".
int per_tower(const Analysis& a, std::size_t noun) {
  if (a.raw(noun + 1) == "of" && whole(a, noun + 2)) return whole(a, noun + 2);
  for (std::size_t i = noun + 1; i + 1 < a.size() && i < noun + 6; ++i) {
    const std::string& n = a.raw(i + 1);
    if (whole(a, i) && (n == "high" || n == "tall" || n == "each" || n == "apiece")) return whole(a, i);
  }
  return 0;
}

bool each_corner(const Analysis& a) {
  return a.has_seq("each corner") || a.has_seq("every corner") || a.has_seq("all four corners") ||
         a.has_seq("4 corners") || a.has_seq("the four corners");
}

std::vector<std::string> anchors_for(int towers, bool corners) {
  if (corners || towers == 4) return {"front_left_corner", "front_right_corner", "back_left_corner", "back_right_corner"};
  if (towers == 2) return {"left_side", "right_side"};
  if (towers == 3) return {"left_side", "center", "right_side"};
  return {};
}

}  // namespace

std::optional<Interpretation> several_towers(TaskFrame& f) {
  const Analysis& a = f.a;
  int towers = 0, each = 0;
  const bool corners = each_corner(a);
  for (std::size_t i = 0; i < a.size() && !each; ++i) {
    if (!tower_noun(a.raw(i))) continue;
    const bool plural = a.raw(i).back() == 's';
    if (plural && i > 0 && whole(a, i - 1) >= 2) towers = whole(a, i - 1);
    else if (!plural && corners) towers = 4;
    else continue;
    each = per_tower(a, i);
  }
  if (towers < 2 || each < 1 || f.type.empty() || f.target.empty()) return std::nullopt;
  const auto anchors = anchors_for(towers, corners);
  if (anchors.empty() || (corners && towers != 4)) {
    return clarify("Where should the " + std::to_string(towers) + " towers stand? I can put two in the halves of " +
                       f.target + ", three along it, or four on its corners.",
                   {"two towers", "three towers", "four towers"});
  }
  json prog = json::array();
  if (!f.source.empty() && f.source == f.target) {
    // in place: towers of the free ones, each at its own place on the table they stand on
    const auto names = free_objects(a, f.type, f.source, {});
    if (static_cast<int>(names.size()) < towers * each) {
      return refuse("Only " + std::to_string(names.size()) + " " + plural(f.type) + " on " + f.source +
                    " are free, and " + std::to_string(towers) + " towers of " + std::to_string(each) + " need " +
                    std::to_string(towers * each) + ".");
    }
    for (int t = 0; t < towers; ++t) {
      const std::vector<std::string> group(names.begin() + t * each, names.begin() + (t + 1) * each);
      for (const auto& p : tower_program(group, f.target, anchors[static_cast<std::size_t>(t)])) prog.push_back(p);
    }
    return program(prog, f.conf);
  }
  for (int t = 0; t < towers; ++t) {
    json p = f.p;
    p["object_type"] = f.type;
    p["count"] = each;
    p["anchor"] = anchors[static_cast<std::size_t>(t)];
    prog.push_back(p);
  }
  return program(prog, f.conf);
}

}  // namespace mortar::interpret::internal
