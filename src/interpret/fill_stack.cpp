#include <algorithm>
#include <cmath>

#include "fill_order.hpp"
#include "fill_towers.hpp"
#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// A stated height ("about a foot high", "3 metres tall") in objects of `type`, or 0.
int count_for_height(const TaskFrame& f, const std::string& type) {
  for (const auto& l : f.lengths) {
    if (!f.near_word(l, {"high", "tall", "height", "top"}, 2)) continue;
    const auto names = f.a.index->of_type(type);
    if (names.empty()) return 0;
    const double h = f.a.index->scene().find(names[0])->size.z();
    return std::max(1, static_cast<int>(std::lround(l.metres / h)));
  }
  return 0;
}

}  // namespace

// STACK: a tower of objects, how many, where. Named objects and towers on the surface the
// objects stand on are piled one on the other (the bottom one stays where it stands).
Interpretation fill_stack(TaskFrame& f) {
  const Answer& ans = f.a.answer;
  if (auto r = several_towers(f)) return *r;
  const std::string anchor = f.anchor ? f.anchor->anchor : "";
  if (!f.named_movables.empty() && !f.target.empty() &&
      !(f.movable && f.movable->kind == Mention::Kind::kType && f.movable->plural)) {
    std::vector<std::string> names;
    for (const auto* m : f.named_movables) {
      for (const auto& n : m->names) {
        if (!contains(names, n)) names.push_back(n);
      }
    }
    const bool stays = f.a.index->scene().support_of(names[0]) == f.target && anchor.empty();
    return program(tower_program(names, stays ? "" : f.target, anchor), f.conf);
  }
  int count = f.explicit_count ? f.explicit_count : (f.c.total ? f.c.total : f.c.high);
  if (!count) count = count_for_height(f, f.type);
  if (!count && ans.count) count = ans.count;
  const bool in_place = !f.source.empty() && f.source == f.target;
  const bool all_of_them = (f.movable && (f.movable->definite || f.movable->plural)) || f.a.has_raw("highest") ||
                           f.a.has_raw("tallest") || f.a.has("everything") || f.a.has_raw("all");
  if (!count && in_place && !all_of_them) {
    // "we need a small tower": of how many? (all of them only when they are named)
    return clarify("How many " + plural(f.type) + " should the tower have?", {"2", "3", "4"});
  }
  if (!count) {
    if (f.available == 0) return clarify("How many " + plural(f.type) + " should I stack?", {"3", "5"});
    count = f.available;
    f.conf -= 0.08;
  }
  if (in_place) {
    // in place: a tower of the free ones, its bottom where it stands
    auto names = free_objects(f.a, f.type, f.source, {});
    if (f.movable && f.movable->kind == Mention::Kind::kType && !f.movable->names.empty() &&
        f.movable->names.size() < f.a.index->of_type(f.type).size()) {
      // "the three red blocks … where they are": of those the words pick only
      std::erase_if(names, [&](const std::string& n) { return !contains(f.movable->names, n); });
    }
    if (static_cast<int>(names.size()) < count) {
      return refuse("Only " + std::to_string(names.size()) + " " + plural(f.type) + " on " + f.source +
                    " are free to stack, not " + std::to_string(count) + ".");
    }
    names.resize(static_cast<std::size_t>(count));
    return program(tower_program(names, anchor.empty() ? "" : f.target, anchor), f.conf);
  }
  f.p["object_type"] = f.type;
  f.p["count"] = count;
  if (!anchor.empty()) f.p["anchor"] = anchor;
  return program(json::array({f.p}), f.conf);
}

}  // namespace mortar::interpret::internal
