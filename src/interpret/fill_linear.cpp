#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "row_direction.hpp"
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

// Which way the row runs by the words, relative to the target table: "front to back", "along the
// left edge", "a vertical line" (top-down corpus style), "crossways"; "" when no word says it.
std::string said_direction(const TaskFrame& f) {
  const Analysis& a = f.a;
  if (const auto rel = edge_relation_direction(a); !rel.along.empty()) return rel.along;
  const bool front_and_back = (a.has_seq("from the front") && a.has_seq("to the back")) ||
                              (a.has_seq("from the back") && a.has_seq("to the front"));
  if (front_and_back || a.has_seq("front to back") || a.has_seq("back to front") || a.has_seq("along the left") ||
      a.has_seq("along the right") || a.has_raw("depthwise") || a.has_raw("vertical") || a.has_raw("vertically"))
    return "front_back";
  if (a.has_seq("left to right") || a.has_seq("right to left") || a.has_seq("along the front") ||
      a.has_seq("along the back") || a.has_seq("side to side") || a.has_raw("horizontal") ||
      a.has_raw("horizontally"))
    return "left_right";
  const bool lengthways = a.has_raw("lengthways") || a.has_raw("lengthwise") || a.has_raw("longways");
  const bool crossways = a.has_raw("crossways") || a.has_raw("crosswise") || a.has_raw("widthways");
  if ((lengthways && !f.named_movables.empty()) || crossways) {
    // relative to the table: lengthways runs along its longer side
    const auto* t = f.a.index->scene().find(f.target);
    const bool long_x = !t || t->size.x() >= t->size.y();
    return long_x == lengthways ? "left_right" : "front_back";
  }
  return "";
}

// "evenly spaced from the left edge to the right edge", "edge to edge", "across the whole table":
// the first and last objects flush with the two edges.
bool spans_edge_to_edge(const Analysis& a) {
  return a.has_seq("edge to edge") || a.has_seq("end to end of the") ||
         (a.has_seq("from the left") && a.has_seq("to the right")) ||
         (a.has_seq("from the front") && a.has_seq("to the back")) ||
         (a.has_seq("from the back") && a.has_seq("to the front")) ||
         (a.has_seq("from the right") && a.has_seq("to the left")) || a.has_seq("full length") ||
         a.has_seq("whole length");
}

// Long pieces (studs, joists) "running front to back, 300 mm on centres": the words say which way
// each piece lies, and the row of them runs across that.
// "evenly spaced front to back" says which way the spacing runs: the row's direction.
bool words_describe_pieces(const TaskFrame& f, const std::optional<SpacingHit>& sp) {
  const Analysis& a = f.a;
  if ((a.has("perpendicular") && !edge_relation_direction(a).relation) || a.has_seq("end to end") ||
      a.has_seq("along the"))
    return false;
  const bool lie = a.has_raw("running") || a.has_raw("run") || a.has_raw("runs") || a.has_raw("lying") ||
                   a.has_raw("pointing") || a.has_raw("oriented") || a.has_raw("going") || a.has_raw("facing");
  const bool on_centres = sp && sp->kind == SpacingHit::Kind::kPitch && !a.has("spaced") && !a.has("even");
  if (!lie && !on_centres) return false;
  const auto names = f.a.index->of_type(f.type);
  if (names.empty()) return false;
  const auto size = f.a.index->scene().find(names[0])->size;
  return std::max(size.x(), size.y()) >= 3.0 * std::min(size.x(), size.y());
}

// A row "along the front" starts at that edge, not in the front half (CONTRACT §2 "along").
std::string as_row_edge(std::string an) {
  if (an.size() > 5 && an.substr(an.size() - 5) == "_side") an = an.substr(0, an.size() - 5) + "_edge";
  return an;
}

// The one group the words picked out of its kind by something no filter carries ("the small
// blocks"), when the row takes all of it; nothing otherwise.
std::optional<json> picked_by_size(const TaskFrame& f, int count) {
  if (f.named_movables.size() != 1 || f.p.contains("filter") || f.p.contains("objects")) return std::nullopt;
  const Mention& m = *f.named_movables[0];
  if (m.names.size() < 2) return std::nullopt;
  if (count && count != static_cast<int>(m.names.size())) return std::nullopt;
  if (m.names.size() >= f.a.index->of_type(f.type).size()) return std::nullopt;
  json objs = json::array();
  for (const auto& n : m.names) objs.push_back(n);
  return objs;
}

}  // namespace

bool pieces_lie_a_way(const TaskFrame& f) {
  if (f.on_top || f.next_to || said_direction(f).empty()) return false;
  const int count = f.explicit_count ? f.explicit_count : f.c.total;
  int named = 0;
  for (const auto* m : f.named_movables) named += static_cast<int>(m->names.size());
  // one long piece "running from the front edge to the back": the words say which way it lies,
  // so it is not turned to fit (the planner refuses when it does not fit that way)
  if (count < 1 && named < 2) return false;
  return words_describe_pieces(f, read_spacing(f.a, f.lengths));
}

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
  const std::string direction = said_direction(f);
  if (!named_movables.empty() && !target.empty() && !p.contains("spacing_m") &&
             lengths.empty() && !read_spacing(a, lengths) && direction.empty() &&
      !(named_movables.size() == 1 && named_movables[0]->plural && f.source == target)) {
    // (a group picked by colour rearranged where it stands, "line up the blue blocks", is a
    // row of its own: it can be respaced)
    // Named objects in a row: put them down side by side.
    json objs = json::array();
    for (const auto* m : named_movables) {
      for (const auto& n : m->names) {
        if (!explicit_count || static_cast<int>(objs.size()) < explicit_count) objs.push_back(n);
      }
    }
    json q = {{"op", "PLACE"}, {"objects", objs}, {"target", target}};
    if (anchor) q["anchor"] = anchor->anchor;
    return program(json::array({q}), conf);
  }
    p["object_type"] = type;
    // "a row of 3 on table a": the count after "row of" (read as the row's columns)
    int count = explicit_count ? explicit_count : c.total ? c.total : c.columns;
    const bool each_named = named_movables.size() >= 2 &&
        std::all_of(named_movables.begin(), named_movables.end(), [](const Mention* m) { return m->names.size() == 1; });
    if (each_named) {
      // "the red, blue and green blocks in a row with 3 cm between them": those, in that order
      json objs = json::array();
      for (const auto* m : named_movables) objs.push_back(m->names[0]);
      p["objects"] = objs;
      count = static_cast<int>(objs.size());
    } else if (const auto group = picked_by_size(f, count)) {
      // "the small blocks in a row": those, not any of the kind (their width sets a gap's pitch)
      p["objects"] = *group;
      count = static_cast<int>(group->size());
    }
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
    // "parallel to the left edge", "perpendicular to the front edge": which way the row runs
    const bool to_edge = edge_relation_direction(a).relation;
    const bool perpendicular = (a.has("perpendicular") && !to_edge) || a.has_seq("end to end") || a.has_raw("lengthwise");
    const bool parallel = (a.has("parallel") && !to_edge) || a.has_seq("side by side");
    if (perpendicular) p["orientation"] = "perpendicular";
    else if (parallel) p["orientation"] = "parallel";
    const auto sp = read_spacing(a, lengths);
    if (sp && sp->kind == SpacingHit::Kind::kTouching && !parallel) {
      // a row of objects touching end to end is one course of a wall
      json w = {{"op", "WALL"}, {"object_type", type}, {"layers", 1}, {"per_layer", count}, {"joint_gap_m", 0.0}};
      if (p.contains("source")) w["source"] = p["source"];
      if (p.contains("target")) w["target"] = p["target"];
      if (anchor) w["anchor"] = as_row_edge(anchor->anchor);
      if (a.has_seq("front to back") || a.has_seq("back to front")) w["along"] = "front_back";
      return program(json::array({w}), conf - 0.05);
    }
    if (sp && sp->kind == SpacingHit::Kind::kTouching) p["spacing"] = "touching";  // side by side
    if (sp && sp->kind != SpacingHit::Kind::kTouching) {
      double spacing = sp->metres;
      if (sp->kind == SpacingHit::Kind::kGap) {
        // a clear gap between neighbours: add the width along the row of the objects the row
        // takes (the ones named, else the first of the kind) (CONTRACT §2)
        const auto names = idx.of_type(type);
        const std::string first = p.contains("objects") ? p["objects"][0].get<std::string>()
                                  : names.empty()       ? std::string()
                                                        : names[0];
        if (const auto* o = first.empty() ? nullptr : idx.scene().find(first)) {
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
    if (p.value("spacing", "") == "even" && spans_edge_to_edge(a)) p["span"] = "full";
    const bool pieces = !direction.empty() && !perpendicular && words_describe_pieces(f, sp);
    if (pieces) {
      // the way the pieces lie was said: they are not turned to make the row fit
      p["along"] = direction == "front_back" ? "left_right" : "front_back";
      p["fit"] = false;
    }
    else if (!direction.empty()) p["along"] = direction;
    if (anchor) {
      p["start"] = as_row_edge(anchor->anchor);
    } else if (pieces) {
      // the direction words said which way each piece lies, not where the row starts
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
