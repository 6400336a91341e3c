#include "tasks.hpp"

#include <algorithm>
#include <cmath>

#include "arrange.hpp"
#include "lay.hpp"
#include "supply.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Along;
using primitives::Anchor;

constexpr double kMaxEvenPitch = 0.20;  // [m] "evenly spaced" spreads no wider, leaving room to refine
constexpr double kMinGap = 0.005;       // [m] least gap left between objects side by side
constexpr double kTouch = 0.0005;       // [m] "touching": side by side with no visible gap
constexpr double kEvenGap = 0.02;       // [m] gap "evenly spaced" leaves between objects wider than its pitch

}  // namespace

// Shared with the other expanders (lay.hpp).
Expected<const scene::Object*> target_of(const scene::Scene& scene, const std::string& name) {
  const scene::Object* t = scene.find(name);
  if (!t) return Error(ErrorCode::kNotFound, "There is no object called " + name + " in the scene.");
  return t;
}

// Largest extents of the objects: they may differ slightly; lay out for the largest.
Vec3 max_size(const std::vector<const scene::Object*>& objs) {
  Vec3 s = Vec3::Zero();
  for (const auto* o : objs) s = s.cwiseMax(o->size);
  return s;
}

std::string count_of(int n, const std::string& type) {
  return std::to_string(n) + " " + plural(type, n);
}

std::string kind_of(const std::vector<const scene::Object*>& objs) {
  return objs.empty() ? std::string("object") : objs.front()->type;
}

// Local (x, y) of a rectangle point given the arrangement's own axes (u along, v across).
Eigen::Vector2d to_local(Along along, double u, double v) {
  return along == Along::kLeftRight ? Eigen::Vector2d(u, v) : Eigen::Vector2d(-v, u);
}

// The named objects the plan already moves are laid again by this task: their earlier
// placements go.
Layout without_placements_of(const Layout& layout, const std::vector<const scene::Object*>& objs) {
  Layout out = layout;
  std::erase_if(out.placements, [&](const Placement& p) {
    return std::any_of(objs.begin(), objs.end(), [&](const scene::Object* o) { return o->name == p.object; });
  });
  return out;
}

// A task placed at one edge only ("along the front edge", "against the left side"), with no
// distance, position or neighbour said: true when it may slide along x (a front or back edge),
// false along y (a left or right edge); nothing otherwise.
namespace {
std::optional<bool> one_edge(const primitives::Task& t) {
  using primitives::Anchor;
  if (!t.position.empty() || t.beside) return std::nullopt;
  switch (t.anchor) {
    case Anchor::kFrontEdge: case Anchor::kBackEdge: case Anchor::kFrontSide: case Anchor::kBackSide: return true;
    case Anchor::kLeftEdge: case Anchor::kRightEdge: case Anchor::kLeftSide: case Anchor::kRightSide: return false;
    default: return std::nullopt;
  }
}
}  // namespace

// Lays the first option that fits on the target, where the user said, else where it is clear
// of what stands there. `too_big` is the refusal when none fits.
Expected<Applied> lay(const Layout& layout, const scene::Scene& scene, const primitives::Task& t,
                      const std::vector<const scene::Object*>& objs, const std::vector<Option>& options,
                      TaskInfo info, const std::string& too_big, const std::vector<int>& kinds) {
  const scene::Object* target = scene.find(t.target);
  const Surface s = top_surface(*target);
  SpatialIndex state = state_after(layout, scene);
  const std::vector<Rect> obstacles = obstacles_on(s, *target, state, objs, scene);
  const std::size_t tries = t.fit ? options.size() : 1;
  std::optional<std::pair<const Option*, Site>> first_fit;
  for (std::size_t k = 0; k < tries; ++k) {
    const Option& opt = options[k];
    auto site = site_for(t, s, opt.pattern, layout, state, scene);
    if (!site) return site.error();
    if (!fits_on(s, site->centre, opt.pattern.ext_x, opt.pattern.ext_y)) continue;
    if (!first_fit) first_fit.emplace(&opt, *site);
    std::string note = opt.note;
    Eigen::Vector2d c = site->centre;
    // A row starts at the left edge unless told otherwise: that start is no stated place.
    const bool default_start = info.op == "LINEAR" && t.anchor == Anchor::kLeftEdge && t.position.empty() && !t.beside;
    if (!clear_of(c, opt.pattern.ext_x, opt.pattern.ext_y, obstacles)) {
      const auto edge = default_start ? std::nullopt : one_edge(t);
      if (!t.fit || (site->stated && !default_start && !edge)) continue;
      if (site->stated && !default_start) {
        // at the edge the user said, slid along it clear of what stands there, when that can be built
        auto along = free_along_edge(s, c, opt.pattern.ext_x, opt.pattern.ext_y, obstacles, *edge);
        if (!along) continue;
        auto slid = commit_pattern(layout, scene, info, objs, opt.pattern, *along, s,
                                   "Planned " + info.summary + note + ", along that edge clear of what stands on " +
                                       t.target,
                                   state, kinds);
        if (check_layout(slid.layout, scene)) return slid;
        continue;
      }
      auto spot = free_spot(s, c, opt.pattern.ext_x, opt.pattern.ext_y, obstacles);
      if (!spot) continue;
      c = *spot;
      note += ", moved clear of what stands on " + t.target;
    }
    const std::string summary = info.summary;
    return commit_pattern(layout, scene, std::move(info), objs, opt.pattern, c, s, "Planned " + summary + note,
                          std::move(state), kinds);
  }
  if (!t.fit && !first_fit) {
    // Exactly as asked, no adjustment: the layout check says what is wrong with it.
    auto site = site_for(t, s, options[0].pattern, layout, state, scene);
    if (!site) return site.error();
    const std::string summary = info.summary;
    return commit_pattern(layout, scene, std::move(info), objs, options[0].pattern, site->centre, s, "Planned " + summary,
                          state_after(layout, scene), kinds);
  }
  if (first_fit) {
    // It fits only where something stands: lay it as asked, and the layout check names it.
    const std::string summary = info.summary;
    return commit_pattern(layout, scene, std::move(info), objs, first_fit->first->pattern,
                          first_fit->second.centre, s, "Planned " + summary + first_fit->first->note,
                          state_after(layout, scene), kinds);
  }
  return Error(ErrorCode::kInfeasible, too_big).about(t.target);
}


// The task as far as its first object: to learn the objects' size before counting them.
primitives::Task first_only(const primitives::Task& t) {
  primitives::Task one = t;
  if (one.objects.size() > 1) one.objects.resize(1);
  return one;
}

namespace {

std::string size_text(double x, double y) { return metres(x) + " by " + metres(y); }

std::string along_note(Along a, const std::string& target) {
  return std::string(", turned to run ") + (a == Along::kLeftRight ? "left to right" : "front to back") +
         " so it fits on " + target;
}

}  // namespace

Expected<primitives::Wall> wall_counts(primitives::Wall w, const Vec3& size, std::string& note) {
  const double L = size.x(), H = size.z();
  if (w.height_m) {
    const int k = static_cast<int>(std::lround(*w.height_m / H));
    if (k < 1) {
      return Error(ErrorCode::kInfeasible, "A wall " + metres(*w.height_m) + " high is less than one course of " +
                                               metres(H) + ". Ask for at least one course.");
    }
    if (w.layers > 0 && w.layers != k) {
      return Error(ErrorCode::kInfeasible, std::to_string(w.layers) + " courses stand " + metres(w.layers * H) +
                                               " high, not " + metres(*w.height_m) + ". Say the courses or the height.");
    }
    if (w.layers == 0) note += " (" + std::to_string(k) + " courses make " + metres(k * H) + ")";
    w.layers = k;
  }
  if (w.length_m) {
    const double pitch = L + w.joint_gap;
    const int k = static_cast<int>(std::lround((*w.length_m + w.joint_gap) / pitch));
    if (k < 1) {
      return Error(ErrorCode::kInfeasible, "A wall " + metres(*w.length_m) + " long is shorter than one " +
                                               metres(L) + " object. Ask for at least one a course.");
    }
    if (w.per_layer > 0 && w.per_layer != k) {
      return Error(ErrorCode::kInfeasible, std::to_string(w.per_layer) + " a course make a wall " +
                                               metres(w.per_layer * pitch - w.joint_gap) + " long, not " +
                                               metres(*w.length_m) + ". Say the count or the length.");
    }
    if (w.per_layer == 0) note += " (" + std::to_string(k) + " a course make " + metres(k * pitch - w.joint_gap) + ")";
    w.per_layer = k;
  }
  if (w.layers <= 0 || w.per_layer <= 0) {
    return Error(ErrorCode::kInfeasible, "Say how many courses (or how high) and how many a course (or how long) the wall is.");
  }
  return w;
}

namespace {

Pattern wall_pattern(const primitives::Wall& w, const Vec3& size, Along along) {
  const double L = size.x(), W = size.y(), H = size.z();
  const double pitch = L + w.joint_gap;
  const bool running = w.bond == primitives::Bond::kRunning && w.layers > 1;
  const double ext_u = w.per_layer * L + (w.per_layer - 1) * w.joint_gap + (running ? pitch / 2 : 0);
  Pattern p;
  const Eigen::Vector2d ext = to_local(along, ext_u, W).cwiseAbs();
  p.ext_x = ext.x();
  p.ext_y = ext.y();
  const double yaw = along == Along::kLeftRight ? 0.0 : kPi / 2;
  for (int k = 0; k < w.layers; ++k) {  // bottom course first: the build order
    const double shift = (running && k % 2 == 1) ? pitch / 2 : 0.0;
    for (int i = 0; i < w.per_layer; ++i) {
      const double u = -ext_u / 2 + shift + L / 2 + i * pitch;
      const Eigen::Vector2d q = to_local(along, u, 0.0);
      p.slots.push_back({q.x(), q.y(), yaw, k * H});
    }
  }
  return p;
}

}  // namespace

Expected<Applied> expand(const Layout& layout_in, const primitives::Wall& w_in, const scene::Scene& scene) {
  auto target = target_of(scene, w_in.target);
  if (!target) return target.error();
  if (w_in.bed_joint > 0) {
    return Error(ErrorCode::kInfeasible, "The cell lays the courses dry, without mortar, so a " +
                                             std::to_string(static_cast<int>(std::lround(w_in.bed_joint * 1000))) +
                                             " mm bed joint cannot be laid. Leave the bed joint out; head joints of up to 12 mm can be kept.");
  }
  if (w_in.bond != primitives::Bond::kStack || w_in.corner || w_in.opening) return expand_bonded(layout_in, w_in, scene);
  auto probe = choose_objects(layout_in, scene, first_only(w_in), 1, "a wall");
  if (!probe) return probe.error();
  std::string note;
  auto w = wall_counts(w_in, max_size(probe->objects), note);
  if (!w) return w.error();
  const int n = w->layers * w->per_layer;
  const std::string what = "a wall of " + std::to_string(w->layers) + " × " + std::to_string(w->per_layer);
  auto chosen = choose_objects(layout_in, scene, *w, n, what);
  if (!chosen) return chosen.error();
  const auto& objs = chosen->objects;
  const Layout layout = without_placements_of(layout_in, objs);
  const Vec3 size = max_size(objs);
  const Along other = w->along == Along::kLeftRight ? Along::kFrontBack : Along::kLeftRight;
  std::vector<Option> options = {{wall_pattern(*w, size, w->along), note}};
  // Left to right is the default, and may be turned; front to back is only ever said.
  if (w->along == Along::kLeftRight) options.push_back({wall_pattern(*w, size, other), note + along_note(other, w->target)});
  const std::string type = kind_of(objs);
  const std::string summary = "a " + std::to_string(w->layers) + "-layer wall of " + count_of(n, type) +
                              " on " + w->target;
  const Surface s = top_surface(**target);
  const double room = 2 * std::max(s.half_x, s.half_y) - 2 * kEdgeMargin;
  const int most = std::max(0, static_cast<int>(std::floor((room + w->joint_gap) / (size.x() + w->joint_gap) + 1e-9)));
  const std::string too_big = "A wall of " + count_of(w->per_layer, type) + " a course does not fit on " + w->target +
                              ": it is " +
                              metres(options[0].pattern.ext_x > options[0].pattern.ext_y ? options[0].pattern.ext_x
                                                                                          : options[0].pattern.ext_y) +
                              " long, and " + w->target + " is only " + size_text(2 * s.half_x, 2 * s.half_y) +
                              ". Ask for " + (most > 0 ? "at most " + std::to_string(most) : "fewer " + plural(type, 2)) +
                              " a course, or build it on a larger table.";
  return lay(layout, scene, *w, objs, options, {"WALL", chosen->source, w->target, summary}, too_big);
}

Expected<Applied> expand(const Layout& layout_in, const primitives::Grid& g, const scene::Scene& scene) {
  auto target = target_of(scene, g.target);
  if (!target) return target.error();
  const int n = g.rows * g.columns;
  auto chosen = choose_objects(layout_in, scene, g, n,
                               "a " + std::to_string(g.rows) + " × " + std::to_string(g.columns) + " grid");
  if (!chosen) return chosen.error();
  const auto& objs = chosen->objects;
  const Layout layout = without_placements_of(layout_in, objs);
  const Vec3 size = max_size(objs);
  const std::string type = kind_of(objs);
  // A stated pitch is kept: neighbours closer than their size would overlap, in either heading.
  auto pitch_ok = [&](bool turned) {
    const double sx = turned ? size.y() : size.x(), sy = turned ? size.x() : size.y();
    return !g.pitch_m || ((g.columns == 1 || *g.pitch_m >= sx + kTouch - 1e-9) && (g.rows == 1 || *g.pitch_m >= sy + kTouch - 1e-9));
  };
  if ((!pitch_ok(false) && !pitch_ok(true)) || (!g.fit && !pitch_ok(false))) {
    const double need = g.rows == 1 || g.columns == 1 ? std::min(size.x(), size.y()) : std::max(size.x(), size.y());
    return Error(ErrorCode::kInfeasible, "A grid of " + plural(type, 2) + " " + metres(*g.pitch_m) +
                                             " apart centre to centre does not fit: " + plural(type, 2) + " " +
                                             size_text(size.x(), size.y()) + " would overlap. Use at least " +
                                             metres(need + kMinGap) + " centre to centre.").about(g.target);
  }
  auto pattern = [&](bool turned) {
    const double sx = turned ? size.y() : size.x(), sy = turned ? size.x() : size.y();
    if (!pitch_ok(turned)) return Pattern{{}, 1e9, 1e9};  // that heading would overlap: never fits
    const double px = g.pitch_m ? *g.pitch_m : sx + g.gap;
    const double py = g.pitch_m ? *g.pitch_m : sy + g.gap;
    Pattern p;
    p.ext_x = (g.columns - 1) * px + sx;
    p.ext_y = (g.rows - 1) * py + sy;
    for (int r = 0; r < g.rows; ++r) {  // front row first
      for (int col = 0; col < g.columns; ++col) {
        p.slots.push_back({-p.ext_x / 2 + sx / 2 + col * px, -p.ext_y / 2 + sy / 2 + r * py, turned ? kPi / 2 : 0.0, 0.0});
      }
    }
    return p;
  };
  std::vector<Option> options = {{pattern(false), ""},
                                 {pattern(true), ", each " + type + " turned a quarter so it fits on " + g.target}};
  const std::string summary = "a " + std::to_string(g.rows) + " × " + std::to_string(g.columns) +
                              " grid of " + count_of(n, type) + " on " + g.target;
  const Surface s = top_surface(**target);
  const Pattern& asked = options[0].pattern.ext_x < 1e8 ? options[0].pattern : options[1].pattern;
  const std::string too_big = "A " + std::to_string(g.rows) + " × " + std::to_string(g.columns) + " grid of " +
                              plural(type, 2) + " does not fit on " + g.target + ": it needs " +
                              size_text(asked.ext_x, asked.ext_y) + ", and " + g.target + " is only " +
                              size_text(2 * s.half_x, 2 * s.half_y) + ". Ask for fewer rows or columns, or smaller gaps.";
  return lay(layout, scene, g, objs, options, {"GRID", chosen->source, g.target, summary}, too_big);
}

namespace {

// The row's pitch (centre to centre) for the spacing asked, or the refusal.
Expected<double> row_pitch(const primitives::Linear& l, double w_along, double room, const std::string& type) {
  using primitives::Spacing;
  if (l.count <= 1) return 0.0;
  double pitch = 0.0;
  switch (l.spacing_kind) {
    case Spacing::kFixed: pitch = l.spacing; break;
    case Spacing::kGap: pitch = w_along + l.gap; break;
    case Spacing::kTouching: pitch = w_along + kTouch; break;
    case Spacing::kEven:
      pitch = (room - w_along) / (l.count - 1);
      // Spread no wider than kMaxEvenPitch, but never closer than a small gap for that reason.
      if (!l.span_full) pitch = std::min(std::max(kMaxEvenPitch, w_along + kEvenGap), pitch);
      if (pitch < w_along + kMinGap) {
        const double need = (l.count - 1) * (w_along + kMinGap) + w_along;
        const int most = std::max(1, static_cast<int>(std::floor((room - w_along) / (w_along + kMinGap) + 1e-9)) + 1);
        return Error(ErrorCode::kInfeasible,
                     "A row of " + count_of(l.count, type) + " does not fit along " + l.target + ": it needs " +
                         metres(need) + ", and " + l.target + " has only " + metres(room) + ". Ask for at most " +
                         count_of(most, type) + ".").about(l.target);
      }
      return pitch;
  }
  if (pitch < w_along + 1e-4 - (l.spacing_kind == Spacing::kTouching ? 1.0 : 0.0)) {
    return Error(ErrorCode::kInfeasible,
                 plural(type, 2) + " " + metres(w_along) + " wide cannot stand " + metres(pitch) +
                     " apart centre to centre: they would overlap. Use at least " +
                     metres(w_along + kMinGap) + ".").about(l.target);
  }
  return pitch;
}

bool starts_far(const primitives::Linear& l, Along along) {
  using primitives::Edge;
  if (along == Along::kLeftRight && l.position.x) return l.position.x->edge == Edge::kRight;
  if (along == Along::kFrontBack && l.position.y) return l.position.y->edge == Edge::kBack;
  return (along == Along::kLeftRight &&
          (l.anchor == Anchor::kRightEdge || l.anchor == Anchor::kFrontRightCorner ||
           l.anchor == Anchor::kBackRightCorner || l.anchor == Anchor::kRightSide)) ||
         (along == Along::kFrontBack &&
          (l.anchor == Anchor::kBackEdge || l.anchor == Anchor::kBackLeftCorner ||
           l.anchor == Anchor::kBackRightCorner || l.anchor == Anchor::kBackSide));
}

// The slots of a row of l.count running `along` at `pitch`, first at the start the words say.
Pattern row_pattern(const primitives::Linear& l, Along along, double pitch, double w_along, double w_across) {
  const double ext_u = (l.count - 1) * pitch + w_along;
  const Eigen::Vector2d ext = to_local(along, ext_u, w_across).cwiseAbs();
  const bool far = starts_far(l, along);
  const double base_yaw = along == Along::kLeftRight ? 0.0 : kPi / 2;
  const double yaw = base_yaw + (l.parallel ? kPi / 2 : 0.0);
  Pattern p;
  p.ext_x = ext.x();
  p.ext_y = ext.y();
  for (int i = 0; i < l.count; ++i) {
    const int k = far ? l.count - 1 - i : i;
    const Eigen::Vector2d q = to_local(along, -ext_u / 2 + w_along / 2 + k * pitch, 0.0);
    p.slots.push_back({q.x(), q.y(), yaw, 0.0});
  }
  return p;
}

}  // namespace

Expected<Applied> expand(const Layout& layout_in, const primitives::Linear& l, const scene::Scene& scene) {
  auto target = target_of(scene, l.target);
  if (!target) return target.error();
  auto chosen = choose_objects(layout_in, scene, l, l.count, "a row of " + std::to_string(l.count));
  if (!chosen) return chosen.error();
  const auto& objs = chosen->objects;
  const Layout layout = without_placements_of(layout_in, objs);
  const Vec3 size = max_size(objs);
  const std::string type = kind_of(objs);
  // parallel: long sides side by side, so each object's width runs along the row.
  const double w_along = l.parallel ? size.y() : size.x();
  const double w_across = l.parallel ? size.x() : size.y();
  const Surface s = top_surface(**target);
  if (!l.fit) {
    // the way each piece lies was said: a piece longer than the table is across the row is
    // refused in those terms, before any other check names an overhang
    const bool lr = l.along == Along::kLeftRight;
    const double across = 2 * (lr ? s.half_y : s.half_x);
    if (w_across > across - 2 * kEdgeMargin + 1e-9) {
      return Error(ErrorCode::kInfeasible,
                   "A " + type + " is " + metres(w_across) + " long, and " + l.target + " is only " + metres(across) +
                       (lr ? " deep" : " wide") + ": laid " + (lr ? "front to back" : "left to right") +
                       " it would hang over the edge. Lay them " + (lr ? "left to right" : "front to back") +
                       " instead, or use a larger table.").about(l.target);
    }
  }
  std::vector<Option> options;
  std::optional<Error> refusal;
  std::string apart;  // ", 0.20 m apart": the asked way's pitch, said in every option's message
  std::vector<Along> ways = {l.along};
  // Left to right is the default, and may be turned; front to back is only ever said.
  if (l.along == Along::kLeftRight) ways.push_back(Along::kFrontBack);
  for (Along along : ways) {
    const double room = 2 * (along == Along::kLeftRight ? s.half_x : s.half_y) - 2 * kEdgeMargin;
    auto pitch = row_pitch(l, w_along, room, type);
    if (!pitch) {
      if (!refusal) refusal = pitch.error();
      if (options.empty()) options.push_back({Pattern{{}, 1e9, 1e9}, ""});  // keeps the order: asked first
      continue;
    }
    const bool asked_way = options.empty();
    if (asked_way && l.count > 1) apart = ", " + metres(*pitch) + " apart";
    options.push_back({row_pattern(l, along, *pitch, w_along, w_across), apart + (asked_way ? "" : along_note(along, l.target))});
    // "evenly spaced" left free: closer together the way it was asked before it is turned, where
    // something stands in the way of the wider spread
    const double tight = w_along + kEvenGap;
    if (asked_way && l.spacing_kind == primitives::Spacing::kEven && !l.span_full && *pitch > tight + 1e-6)
      options.push_back({row_pattern(l, along, tight, w_along, w_across),
                         ", " + metres(tight) + " apart, closer together"});
  }
  if (!l.fit && refusal) return *refusal;
  const std::string summary = "a row of " + count_of(l.count, type) + " on " + l.target;
  const std::string too_big = refusal ? refusal->message()
      : "A row of " + count_of(l.count, type) + " does not fit on " + l.target +
        (l.along == Along::kFrontBack ? " running front to back" : "") + ": it needs " +
        size_text(options[0].pattern.ext_x, options[0].pattern.ext_y) + ", and " + l.target + " is only " +
        size_text(2 * s.half_x, 2 * s.half_y) + ". Ask for fewer " + plural(type, 2) +
        (l.along == Along::kFrontBack ? ", or lay it left to right." : " or less spacing.");
  return lay(layout, scene, l, objs, options, {"LINEAR", chosen->source, l.target, summary}, too_big);
}

Expected<Applied> expand(const Layout& layout_in, const primitives::Stack& st_in, const scene::Scene& scene) {
  auto target = target_of(scene, st_in.target);
  if (!target) return target.error();
  primitives::Stack st = st_in;
  // The named ends are objects of the tower too.
  if (!st.bottom.empty() && std::find(st.objects.begin(), st.objects.end(), st.bottom) == st.objects.end()) {
    st.objects.insert(st.objects.begin(), st.bottom);
  }
  if (!st.top.empty() && std::find(st.objects.begin(), st.objects.end(), st.top) == st.objects.end()) {
    st.objects.push_back(st.top);
  }
  std::string note;
  if (st.height_m) {
    auto probe = choose_objects(layout_in, scene, first_only(st), 1, "a stack");
    if (!probe) return probe.error();
    const double H = max_size(probe->objects).z();
    const int k = static_cast<int>(std::lround(*st.height_m / H));
    if (k < 1) {
      return Error(ErrorCode::kInfeasible, "A stack " + metres(*st.height_m) + " high is less than one " +
                                               probe->objects.front()->type + " (" + metres(H) + ").");
    }
    if (st.count > 0 && st.count != k) {
      return Error(ErrorCode::kInfeasible, count_of(st.count, probe->objects.front()->type) + " stand " +
                                               metres(st.count * H) + " high, not " + metres(*st.height_m) +
                                               ". Say the count or the height.");
    }
    if (st.count == 0) note = " (" + std::to_string(k) + " make " + metres(k * H) + ")";
    st.count = k;
  }
  if (st.count <= 0) st.count = static_cast<int>(st.objects.size());
  if (st.count <= 0) return Error(ErrorCode::kInfeasible, "Say how many objects the stack has, or how high it is.");
  auto chosen = choose_objects(layout_in, scene, st, st.count, "a stack of " + std::to_string(st.count));
  if (!chosen) return chosen.error();
  std::vector<const scene::Object*> objs = chosen->objects;
  // Order: bottom first, the named top last.
  if (!st.top.empty()) {
    auto it = std::find_if(objs.begin(), objs.end(), [&](const scene::Object* o) { return o->name == st.top; });
    if (it != objs.end()) std::rotate(it, it + 1, objs.end());
  }
  // Unnamed objects from the tower's own table: the nearest to its bottom first, before the
  // tower rises beside them (the gripper's jaws need room around what they pick).
  if (!objs.empty() && scene.rests_on(objs.front()->name, st.target)) {
    const auto named = static_cast<std::ptrdiff_t>(std::min(st.objects.size(), objs.size()));
    const auto end = objs.end() - (!st.top.empty() && named < static_cast<std::ptrdiff_t>(objs.size()) ? 1 : 0);
    const Vec3 at = objs.front()->X_WO.translation();
    auto dist = [&](const scene::Object* o) { return (o->X_WO.translation() - at).head<2>().norm(); };
    if (objs.begin() + std::max<std::ptrdiff_t>(named, 1) < end) {
      std::stable_sort(objs.begin() + std::max<std::ptrdiff_t>(named, 1), end,
                       [&](const scene::Object* a, const scene::Object* b) { return dist(a) < dist(b) - 1e-9; });
    }
  }
  const Layout layout = without_placements_of(layout_in, objs);
  const std::string type = kind_of(objs);
  const std::string summary = "a stack of " + count_of(st.count, type) + " on " + st.target;
  const Surface s = top_surface(**target);
  // In place: a tower keeps its bottom object where it stands, unless told where it goes.
  const scene::Object* base = objs.front();
  const bool said_where = st.anchor != Anchor::kCenter || !st.position.empty() || st.beside;
  if (!said_where && layout.index_of(base->name) < 0 && scene.support_of(base->name) == st.target) {
    const Pose X_SO = s.X_WS.inverse() * base->X_WO;
    const Eigen::Vector2d c(X_SO.translation().x(), X_SO.translation().y());
    const double yaw = yaw_of(X_SO.linear());
    Pattern p;
    double lift = base->size.z();
    for (std::size_t i = 1; i < objs.size(); ++i) {
      p.slots.push_back({0.0, 0.0, yaw, lift});
      lift += objs[i]->size.z();
    }
    const std::vector<const scene::Object*> movers(objs.begin() + 1, objs.end());
    return commit_pattern(layout, scene, {"STACK", chosen->source, st.target, summary}, movers, p, c, s,
                          "Planned " + summary + note + ", on " + base->name + " where it stands");
  }
  const Vec3 size = max_size(objs);
  Pattern p;
  p.ext_x = size.x();
  p.ext_y = size.y();
  double lift = 0.0;
  for (const auto* o : objs) {
    p.slots.push_back({0.0, 0.0, 0.0, lift});
    lift += o->size.z();
  }
  const std::string too_big = "A " + type + " " + size_text(size.x(), size.y()) + " does not fit on " + st.target + ".";
  return lay(layout, scene, st, objs, {{p, note}}, {"STACK", chosen->source, st.target, summary}, too_big);
}

}  // namespace mortar::plan::internal
