#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "spacing.hpp"
#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

constexpr double kRowGap = 0.02;  // [m] the clear gap a row given by its length leaves between objects

// "a row about a metre long": the count of objects (with kRowGap between) whose row comes
// nearest that length, and the gap; none when no length is said or the kind is unknown.
std::optional<std::pair<int, double>> count_for_length(const TaskFrame& f) {
  for (const auto& l : f.lengths) {
    if (f.dimension_of(l) != "long") continue;
    const auto names = f.a.index->of_type(f.type);
    if (names.empty()) return std::nullopt;
    const auto size = f.a.index->scene().find(names[0])->size;
    // a row stands its objects long side across unless told end to end
    const bool end_to_end = f.a.has("perpendicular") || f.a.has_seq("end to end") || f.a.has_raw("lengthwise");
    const double w = end_to_end ? std::max(size.x(), size.y()) : std::min(size.x(), size.y());
    const int n = std::max(1, static_cast<int>(std::lround((l.metres + kRowGap) / (w + kRowGap))));
    return std::make_pair(n, kRowGap);
  }
  return std::nullopt;
}

}  // namespace

// LINEAR: a row of objects, its count, spacing, orientation and start.
Interpretation fill_linear(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Answer& ans = f.a.answer;
  const Analysis& a = f.a;
  auto& named_movables = f.named_movables;
  auto& type = f.type;
  auto& target = f.target;
  auto& lengths = f.lengths;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& conf = f.conf;
  if (!named_movables.empty() && !target.empty() && !p.contains("spacing_m") &&
             lengths.empty() && !read_spacing(a, lengths) &&
      !(named_movables.size() == 1 && named_movables[0]->plural && f.source == target)) {
    // (a group picked by colour rearranged where it stands, "line up the blue blocks", is a
    // row of its own: it can be respaced)
    // Named objects in a row: put them down side by side.
    json objs = json::array();
    for (const auto* m : named_movables) {
      for (const auto& n : m->names) objs.push_back(n);
    }
    json q = {{"op", "PLACE"}, {"objects", objs}, {"target", target}};
    if (anchor) q["anchor"] = anchor->anchor;
    return program(json::array({q}), conf);
  }
    p["object_type"] = type;
    // "a row of 3 on table a": the count after "row of" (read as the row's columns)
    int count = explicit_count ? explicit_count : c.total ? c.total : c.columns;
    if (!count && ans.count) count = ans.count;
    if (!count) {
      if (const auto fit = count_for_length(f)) {
        count = fit->first;
        p["gap_m"] = fit->second;
      }
    }
    if (!count) {
      if (available == 0) return clarify("How many " + plural(type) + " should I line up?", {"3", "5"});
      count = available;
      conf -= 0.1;
    }
    p["count"] = count;
    const bool perpendicular = a.has("perpendicular") || a.has_seq("end to end") || a.has_raw("lengthwise");
    const bool parallel = a.has("parallel") || a.has_seq("side by side");
    if (perpendicular) p["orientation"] = "perpendicular";
    else if (parallel) p["orientation"] = "parallel";
    const auto sp = read_spacing(a, lengths);
    if (sp && sp->kind == SpacingHit::Kind::kTouching && !parallel) {
      // a row of objects touching end to end is one course of a wall
      json w = {{"op", "WALL"}, {"object_type", type}, {"layers", 1}, {"per_layer", count}, {"joint_gap_m", 0.0}};
      if (p.contains("source")) w["source"] = p["source"];
      if (p.contains("target")) w["target"] = p["target"];
      if (anchor) w["anchor"] = anchor->anchor;
      if (a.has_seq("front to back") || a.has_seq("back to front")) w["along"] = "front_back";
      return program(json::array({w}), conf - 0.05);
    }
    if (sp && sp->kind == SpacingHit::Kind::kTouching) p["spacing"] = "touching";  // side by side
    if (sp && sp->kind != SpacingHit::Kind::kTouching) {
      double spacing = sp->metres;
      if (sp->kind == SpacingHit::Kind::kGap) {
        // a clear gap between neighbours: add the object's width along the row (CONTRACT §2)
        const auto names = idx.of_type(type);
        if (!names.empty()) {
          const auto* o = idx.scene().find(names[0]);
          const double wid = perpendicular ? std::max(o->size.x(), o->size.y()) : std::min(o->size.x(), o->size.y());
          spacing += wid;
        }
      }
      if (spacing < 0.01 || spacing > 2.0)
        return clarify("The spacing must be between 1 cm and 2 m, centre to centre. What spacing should I use?",
                       {"30 cm apart", "evenly spaced"});
      p["spacing"] = "fixed";
      p["spacing_m"] = spacing;
    }
    if (!p.contains("spacing") && (a.has("even") || a.has("spaced"))) p["spacing"] = "even";
    if (a.has_seq("front to back") || a.has_seq("back to front") || a.has_seq("along the left") ||
        a.has_seq("along the right") || a.has_raw("depthwise"))
      p["along"] = "front_back";
    else if (a.has_seq("left to right") || a.has_seq("right to left") || a.has_seq("along the front") ||
             a.has_seq("along the back"))
      p["along"] = "left_right";
    if (anchor) {
      std::string an = anchor->anchor;
      if (an.size() > 5 && an.substr(an.size() - 5) == "_side") an = an.substr(0, an.size() - 5) + "_edge";
      p["start"] = an;
    } else if (a.has_seq("right to left")) {
      p["start"] = "right_edge";
    } else if (a.has_seq("back to front")) {
      p["start"] = "back_edge";
    } else if (a.has_seq("front to back")) {
      p["start"] = "front_edge";
    }
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
