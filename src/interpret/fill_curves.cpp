// Curves and steps (issue 14): "a curved wall of radius 1.5 m, a quarter circle", "lay 8
// bricks in an arc of radius 1 m", "a ring of 12 blocks" (ARC); "a pyramid of 6 bricks",
// "stairs of 3 steps", "a wall racked back at the left end" (STEPPED). The shape word picks the
// op; source, target and type come from the same stages as every task; the sizes are read here.
#include "fill_curves.hpp"

#include <cmath>

#include "task_frame.hpp"
#include "refine_parse.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

bool any_raw(const Analysis& a, std::initializer_list<std::string_view> words) {
  for (auto w : words) {
    if (a.has_raw(w)) return true;
  }
  return false;
}

bool any_seq(const Analysis& a, std::initializer_list<std::string_view> seqs) {
  for (auto s : seqs) {
    if (a.has_seq(s)) return true;
  }
  return false;
}

// The number right before word k ("3 steps", "three-step"), or 0.
int number_before(const Analysis& a, std::size_t k) {
  if (k > 0 && a.w()[k - 1].is_num && a.w()[k - 1].num >= 1 && a.w()[k - 1].num == std::floor(a.w()[k - 1].num))
    return static_cast<int>(a.w()[k - 1].num);
  return 0;
}

// The number a few words before word k across "at / on / in the" ("3 at the bottom"), or 0.
int number_ahead(const Analysis& a, std::size_t k) {
  std::size_t j = k;
  while (j > 0 && (a.raw(j - 1) == "the" || a.raw(j - 1) == "at" || a.raw(j - 1) == "on" || a.raw(j - 1) == "in" ||
                   a.raw(j - 1) == "along" || a.raw(j - 1) == "across") && k - j < 3)
    --j;
  return j < k ? number_before(a, j) : 0;
}

// The number right after word k ("steps: 3", "base 4", "of 4"), or 0.
int number_after(const Analysis& a, std::size_t k) {
  std::size_t j = k + 1;
  while (j < a.size() && (a.raw(j) == "of" || a.raw(j) == ":" || a.raw(j) == "=")) ++j;
  if (j < a.size() && a.w()[j].is_num && a.w()[j].num >= 1 && a.w()[j].num == std::floor(a.w()[j].num))
    return static_cast<int>(a.w()[j].num);
  return 0;
}

// The first number next to one of `words`, before or after it.
int count_by(const Analysis& a, std::initializer_list<std::string_view> words, bool after_too = true) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    bool hit = false;
    for (auto w : words) hit = hit || a.raw(k) == w;
    if (!hit) continue;
    if (int n = number_before(a, k)) return n;
    if (int n = number_ahead(a, k)) return n;
    if (after_too) {
      if (int n = number_after(a, k)) return n;
    }
  }
  return 0;
}

std::optional<double> arc_angle(const Analysis& a) {
  if (any_seq(a, {"quarter circle", "quarter of a circle", "quarter of circle", "quarter-circle", "quarter ring",
                  "quarter round", "quarter arc", "quarter turn", "quarter of a ring", "quarter"}))
    return 90.0;
  if (any_seq(a, {"half circle", "half a circle", "half of a circle", "half-circle", "half ring", "half round",
                  "half arc"}) || any_raw(a, {"semicircle", "semicircular", "semi"}))
    return 180.0;
  if (any_seq(a, {"third of a circle", "third circle"})) return 120.0;
  if (const auto ang = find_angle(a.w()); ang && ang->explicit_unit) return ang->deg;  // "90 degrees", not "8 bricks"
  if (any_seq(a, {"full circle", "whole circle", "closed circle", "complete circle", "in a circle", "into a circle",
                  "as a circle", "a circle of", "circle of"}) || any_raw(a, {"ring", "rings", "circular"}))
    return 360.0;
  return std::nullopt;
}

std::optional<double> arc_radius(const Analysis& a) {
  for (const auto& l : find_lengths(a.w())) {
    for (std::size_t k = l.begin > 4 ? l.begin - 4 : 0; k < l.end + 3 && k < a.size(); ++k) {
      if (a.raw(k) == "radius" || a.raw(k) == "radii") return l.metres;
      if (a.raw(k) == "diameter" || a.raw(k) == "across") return l.metres / 2;
    }
  }
  return std::nullopt;
}

// Which stepped shape the words name, or "".
std::string step_shape(const Analysis& a) {
  if (a.has_raw("pyramid")) return "pyramid";
  if (any_raw(a, {"racked", "racking"}) || any_seq(a, {"rack back", "rack it back", "stepped end", "step back",
                                                           "steps back", "stepped back", "toothed end"}))
    return "racked_end";
  if (any_raw(a, {"stairs", "staircase", "stair", "stairway"}) || any_seq(a, {"step higher", "steps high"}) ||
      count_by(a, {"steps"}, false) > 0 || any_seq(a, {"in steps", "into steps", "as steps", "of steps"}))
    return "stairs";
  return "";
}

bool arc_words(const Analysis& a) {
  return any_raw(a, {"arc", "arcs", "curve", "curved", "curving", "ring", "rings", "circle", "circular",
                     "semicircle", "semicircular"}) ||
         any_seq(a, {"quarter circle", "half circle"});
}

// Reads the ARC sizes into p; asks when two of count, radius and angle are not there.
Interpretation fill_arc(TaskFrame& f) {
  const Analysis& a = f.a;
  json& p = f.p;
  p["op"] = "ARC";
  p["object_type"] = f.type;
  const bool wall = a.has("wall") || a.has_raw("walls") || a.has("course") || a.has("layer");
  p["form"] = wall ? "wall" : "row";
  int count = f.explicit_count ? f.explicit_count : f.c.total;
  if (wall && f.c.per_layer) count = f.c.per_layer;
  const int layers = f.c.layers ? f.c.layers : f.c.high;
  if (wall && layers > 1) {
    p["layers"] = layers;
    if (count && !f.c.per_layer && count % layers == 0 && count > layers) count /= layers;
  }
  const auto angle = arc_angle(a);
  const auto radius = arc_radius(a);
  if (count) p["count"] = count;
  if (angle) p["angle_deg"] = std::min(360.0, *angle);
  if (radius) p["radius_m"] = *radius;
  if ((count > 0) + angle.has_value() + radius.has_value() < 2) {
    const std::string what = wall ? "the curved wall" : "the arc";
    if (!count && f.available > 0 && (angle || radius)) {
      p["count"] = f.available;  // "lay the bricks in a ring": all of them
      f.conf -= 0.1;
    } else {
      return clarify("How big should " + what + " be: its radius, or how far round it turns?",
                     {"a quarter circle", "a half circle", "a radius of 1 m"});
    }
  }
  for (const auto& l : f.lengths) {
    if (!f.near_word(l, {"joint", "joints", "mortar", "gap", "gaps", "apart", "spacing", "spaced"}, 3)) continue;
    if (wall && l.metres > 0.012 + 1e-12)
      return clarify("A joint can be at most 12 mm wide. What joint width should I use?", {"10 mm joints", "5 mm joints"});
    p[wall ? "joint_gap_m" : "gap_m"] = l.metres;
  }
  if (wall && (a.has("running") || a.has_raw("staggered") || a.has_raw("interlocking"))) p["bond"] = "running";
  if (any_seq(a, {"opening to the back", "open to the back", "hollow to the back", "bowing forward", "bulging forward",
                  "bulging toward the front", "curving toward the front"}))
    p["opens"] = "forward";
  if (f.anchor) p["anchor"] = f.anchor->anchor;
  return program(json::array({p}), f.conf);
}

// Reads the STEPPED sizes into p.
Interpretation fill_stepped(TaskFrame& f, const std::string& shape) {
  const Analysis& a = f.a;
  json& p = f.p;
  p["op"] = "STEPPED";
  p["shape"] = shape;
  p["object_type"] = f.type;
  const int total = f.explicit_count ? f.explicit_count : f.c.total;
  const int layers = f.c.layers ? f.c.layers : 0;
  if (shape == "stairs") {
    int steps = count_by(a, {"steps", "step", "stairs", "treads", "risers"});
    if (steps == 0 && total == 0 && f.c.high > 0) steps = f.c.high;
    if (steps) p["steps"] = steps;
    else if (total) p["count"] = total;
    else return clarify("How many steps should the stairs have?", {"3 steps", "4 steps"});
    if (any_seq(a, {"to the left", "toward the left", "towards the left", "up to the left", "climbing left",
                    "rising left", "high end on the left", "high end at the left", "highest on the left",
                    "tallest on the left", "top on the left"}))
      p["reverse"] = true;
  } else {
    int base = count_by(a, {"base", "bottom", "wide", "across"});
    if (base == 0 && shape == "racked_end" && f.c.per_layer) base = f.c.per_layer;
    if (base == 0 && total && shape == "racked_end" && layers && total < 2 * layers) base = total;
    if (shape == "racked_end") {
      if (!layers) return clarify("How many courses high should the wall be?", {"2 courses", "3 courses"});
      p["layers"] = layers;
      if (any_seq(a, {"right end", "right-hand end", "right side", "the right"})) p["reverse"] = true;
    } else if (layers) {
      p["layers"] = layers;
    }
    if (base) p["base"] = base;
    else if (total) p["count"] = total;
    else return clarify(std::string("How many ") + plural(f.type) + " should the bottom course have?",
                        {"3 at the base", "4 at the base"});
  }
  for (const auto& l : f.lengths) {
    if (f.near_word(l, {"joint", "joints", "gap", "gaps", "apart"}, 3) && l.metres <= 0.012 + 1e-12)
      p["joint_gap_m"] = l.metres;
  }
  if (any_seq(a, {"front to back", "back to front", "toward the back", "towards the back", "lengthwise"}))
    p["along"] = "front_back";
  if (f.anchor) p["anchor"] = f.anchor->anchor;
  return program(json::array({p}), f.conf);
}

}  // namespace

std::string curve_or_step_op(const Analysis& a) {
  // "stack up two pyramids": pyramids counted as objects are things to pick, not a shape
  if (a.has_raw("pyramids")) return "";
  if (!step_shape(a).empty()) return "STEPPED";
  if (arc_words(a)) return "ARC";
  return "";
}

std::string shape_task(const Analysis& a, std::size_t i) {
  const std::string& r = a.raw(i);
  std::string op;
  if (r == "arc" || r == "curve" || r == "curved" || r == "ring" || r == "circle" || r == "semicircle") op = "ARC";
  if (r == "pyramid" || r == "stairs" || r == "staircase" || r == "steps" || r == "stairway") op = "STEPPED";
  if (op.empty() || !a.ctx) return "";
  for (const auto& t : a.ctx->plan_tasks) {
    if (t.op == op) return op;
  }
  return "";
}

std::optional<Interpretation> curves_and_steps(const Analysis& a) {
  const std::string op = curve_or_step_op(a);
  if (op.empty()) return std::nullopt;
  // "move the ring 5 cm left", "rotate the pyramid": a change of what is planned
  if (!detect_refinement(a).empty() && !is_creation(a)) return std::nullopt;
  TaskFrame f(a, op);
  if (auto r = narrow_mentions(f)) return *r;
  if (auto r = assign_roles(f)) return *r;
  if (f.op != op) return std::nullopt;  // "put the brick on top of the pyramid": a place
  place_references(f);
  if (auto r = resolve_source(f)) return *r;
  if (auto r = resolve_target(f)) return *r;
  read_layout_words(f);
  return op == "ARC" ? fill_arc(f) : fill_stepped(f, step_shape(a));
}

}  // namespace mortar::interpret::internal
