#include <algorithm>
#include <cmath>

#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

// STACK: a tower of objects, how many, where.
Interpretation fill_stack(TaskFrame& f) {
  const Answer& ans = f.a.answer;
  auto& movable = f.movable;
  auto& named_movables = f.named_movables;
  auto& type = f.type;
  auto& target = f.target;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& conf = f.conf;
  if (!named_movables.empty() && !target.empty() &&
             !(movable && movable->kind == Mention::Kind::kType && movable->plural)) {
    // Named objects: the first on the target, the others on top of it, in the order given.
    std::vector<std::string> names;
    for (const auto* m : named_movables) {
      for (const auto& n : m->names) {
        if (!contains(names, n)) names.push_back(n);
      }
    }
    json first = {{"op", "PLACE"}, {"objects", json::array({names[0]})}, {"target", target}};
    if (anchor) first["anchor"] = anchor->anchor;
    json prog = json::array({first});
    if (names.size() > 1) {
      json rest = json::array();
      for (std::size_t k = 1; k < names.size(); ++k) rest.push_back(names[k]);
      prog.push_back({{"op", "PLACE"}, {"objects", rest}, {"on_top_of", names[0]}});
    }
    return program(prog, conf);
  }
    p["object_type"] = type;
    int count = explicit_count ? explicit_count : (c.total ? c.total : c.high);
    if (!count && ans.count) count = ans.count;
    if (!count) {
      if (available == 0) return clarify("How many " + plural(type) + " should I stack?", {"3", "5"});
      count = available;
      conf -= 0.08;
    }
    p["count"] = count;
    if (anchor) p["anchor"] = anchor->anchor;
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
