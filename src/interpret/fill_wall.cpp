#include <algorithm>
#include <cmath>

#include "masonry_words.hpp"
#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

// WALL: courses and bricks per course, bond, joints, direction, anchor.
Interpretation fill_wall(TaskFrame& f) {
  const Answer& ans = f.a.answer;
  const Analysis& a = f.a;
  auto& type = f.type;
  auto& lengths = f.lengths;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& conf = f.conf;
    p["object_type"] = type;
    if (auto q = read_masonry(f)) return *q;  // bond, corner, opening (before the counts)
    int layers = c.layers ? c.layers : c.high;
    int per = c.per_layer;
    if (c.cross_a && !layers && !per) {
      per = c.cross_a;
      layers = c.cross_b;
    }
    int total = explicit_count && explicit_count != per ? explicit_count : c.total;
    if (ans.layers) layers = ans.layers;
    if (ans.per_layer) per = ans.per_layer;
    if (!layers && !per && ans.count && total) layers = ans.count;
    // a stated length or height is honoured (the planner turns it into bricks), never dropped
    std::optional<double> length_m, height_m;
    for (const auto& l : lengths) {
      const std::string dim = f.dimension_of(l);
      if (dim == "long") length_m = l.metres;
      else if (dim == "high") height_m = l.metres;
    }
    if (length_m && !per) p["length_m"] = *length_m;
    if (height_m && !layers) p["height_m"] = *height_m;
    const int pool = total ? total : available;
    if (layers && !per && total && total % layers != 0 && !length_m) {
      per = total;  // "a 2-course wall of 3 bricks": three to a course
      conf -= 0.05;
    } else if ((length_m && !per) || (height_m && !layers)) {
      // the planner derives the other from the stated size
    } else if (layers && !per && pool && pool % layers == 0) {
      per = pool / layers;
      conf -= total ? 0.05 : 0.12;
    } else if (per && !layers && pool && pool % per == 0) {
      layers = pool / per;
      conf -= total ? 0.05 : 0.12;
    }
    if (!layers && !per && !height_m && !length_m && total > 0 && available > 0 && total > available) {
      // "a wall of 30 bricks" with 24 to hand: the planner refuses with the count and the way out,
      // rather than asking for a shape that cannot be built anyway
      layers = 1;
      per = total;
    }
    if ((!layers && !height_m) || (!per && !length_m)) {
      auto choices = factor_choices(pool ? pool : 9);
      if (per && !layers)
        return clarify("How many courses high should the wall be? Each course is " + std::to_string(per) + " " +
                           plural(type) + " long.",
                       {"1 course", "2 courses", "3 courses"});
      return clarify("How many layers should the wall have, and how many " + plural(type) + " per layer?", choices);
    }
    if (layers) p["layers"] = layers;
    if (per) p["per_layer"] = per;
    if (p.contains("bond")) {
      // a mason's bond, read with the corner and the opening
    } else if (a.has("running") || a.has_seq("offset layer") || a.has_raw("staggered") ||
        a.has_seq("half bond") || a.has_raw("interlocking") || a.has_raw("overlapping"))
      p["bond"] = "running";
    else if (a.has_seq("stack bond") || a.has_raw("aligned") || a.has_seq("straight joints"))
      p["bond"] = "stack";
    for (const auto& l : lengths) {
      if (f.near_word(l, {"joint", "mortar", "gap", "gaps", "apart", "between", "spacing", "spaced"}, 3)) {
        if (l.metres > 0.012 + 1e-12)
          return clarify("A joint can be at most 12 mm wide. What joint width should I use?",
                         {"10 mm joints", "no joints"});
        p["joint_gap_m"] = l.metres;
      }
    }
    if (a.has_seq("front to back") || a.has_seq("back to front") || a.has_seq("along the left") ||
        a.has_seq("along the right") || a.has_raw("lengthwise") || a.has_raw("depthwise"))
      p["along"] = "front_back";
    else if (a.has_seq("left to right") || a.has_seq("right to left") || a.has_seq("along the front") ||
             a.has_seq("along the back"))
      p["along"] = "left_right";
    if (anchor) p["anchor"] = anchor->anchor;
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
