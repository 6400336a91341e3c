#include <algorithm>
#include <cmath>

#include "fill_order.hpp"
#include "fill_towers.hpp"
#include "pick_order.hpp"
#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// True when length `l` is the height a stack is built to: "20 cm high", "a foot tall", "stack
// them to about 60 cm", "up to half a metre".
bool is_stack_height(const TaskFrame& f, const Length& l) {
  if (f.near_word(l, {"high", "tall", "height", "top"}, 2)) return true;
  for (std::size_t back = 1; back <= 2 && back <= l.begin; ++back) {
    const std::string& r = f.a.raw(l.begin - back);
    if (r == "to") return true;
    if (r != "roughly" && r != "about" && r != "around" && r != "approximately" && r != "nearly" && r != "some") break;
  }
  return false;
}

// A stated height ("about a foot high", "3 metres tall") in objects of `one` (the first of
// those the words choose, else the first of `type`), or 0.
int count_for_height(const TaskFrame& f, const std::string& type, std::string one = "") {
  for (const auto& l : f.lengths) {
    if (!is_stack_height(f, l)) continue;
    if (one.empty() && f.movable && !f.movable->names.empty() && f.a.index->type_of(f.movable->names[0]) == type)
      one = f.movable->names[0];
    if (one.empty() && !f.a.index->of_type(type).empty()) one = f.a.index->of_type(type)[0];
    if (one.empty()) return 0;
    const double h = f.a.index->scene().find(one)->size.z();
    return std::max(1, static_cast<int>(std::lround(l.metres / h)));
  }
  return 0;
}

// "all the red pavers and two grey ones": a counted group of the same kind said beside the
// named ones adds so many of it, top of a pile first.
void add_counted_others(const TaskFrame& f, std::vector<std::string>& names) {
  const std::string type = f.a.index->type_of(names[0]);
  for (const auto& m : f.narrowed) {
    if (m.kind != Mention::Kind::kType || m.count <= 0 || m.type != type || !is_movable(f.a, m) || m.begin == 0)
      continue;
    const std::string& joined = f.a.raw(m.begin - 1);  // said beside them, not as what they go on
    if (joined != "and" && joined != "plus" && joined != "," && joined != "with") continue;
    std::vector<std::string> more = m.names;
    std::erase_if(more, [&](const std::string& n) { return contains(names, n); });
    order_for_picking(f.a.index->scene(), more);
    if (more.size() > static_cast<std::size_t>(m.count)) more.resize(static_cast<std::size_t>(m.count));
    names.insert(names.end(), more.begin(), more.end());
  }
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
    add_counted_others(f, names);
    if (f.named_movables.size() == 1 && names.size() > 1 && names.size() == f.named_movables[0]->names.size()) {
      // "stack the red bricks four high", "… to 30 cm": so many of the group, top of a pile first
      int high = f.c.high ? f.c.high : count_for_height(f, f.a.index->type_of(names[0]), names[0]);
      if (high > 0 && static_cast<std::size_t>(high) < names.size()) names.resize(static_cast<std::size_t>(high));
      if (high > 0 && static_cast<std::size_t>(high) > names.size()) {
        return refuse("There are only " + std::to_string(names.size()) + " of those " + plural(f.a.index->type_of(names[0])) +
                      ", so they cannot stand " + std::to_string(high) + " high. Ask for at most " +
                      std::to_string(names.size()) + ".");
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
