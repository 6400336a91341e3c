#include "arrange.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "mortar/robot/geometry.hpp"
#include "mortar/scene/frames.hpp"
#include "structure.hpp"

namespace mortar::plan::internal {

namespace {

constexpr double kRestTol = 0.002;       // [m] as the layout check
constexpr double kClearGap = 0.01;       // [m] a free spot keeps this from standing objects
constexpr double kSearchStep = 0.01;     // [m] grid of candidate centres
constexpr std::size_t kMaxObstacles = 400;  // beyond this the search is not worth its cost
constexpr double kBesideGap = 0.02;      // [m] default gap to the object beside
constexpr double kJawMargin = 0.005;     // [m] kept between a jaw and a taller neighbour

bool rests_on(const Box& upper, const Box& lower) {
  return std::abs(upper.bottom_z() - lower.top_z()) <= kRestTol && footprints_overlap(upper, lower);
}

// Is anything resting on `name` in `state`?
bool covered(const SpatialIndex& state, const std::string& name) {
  const Box* b = state.find(name);
  if (!b) return false;
  for (const std::string* n : state.near(*b)) {
    if (*n != name && rests_on(*state.find(*n), *b)) return true;
  }
  return false;
}

// The first object in `state` that `box` would cut into, other than `self`.
const std::string* blocker(const SpatialIndex& state, const Box& box, const std::string& self) {
  for (const std::string* n : state.near(box)) {
    if (*n != self && boxes_overlap(box, *state.find(*n), 0.001)) return n;
  }
  return nullptr;
}

// How far the jaws hang over an object of `size` on each side, along its x and its y (negative
// where the object is the wider).
Eigen::Vector2d jaw_overhang(const Vec3& size, const robot::JawFootprint& jaw) {
  return {jaw.half_x - size.x() / 2, jaw.half_y - size.y() / 2};
}

// The space the gripper's jaws take above an object set down as `at`, where they are wider than
// it: its top face grown to the jaws' footprint, as high as they reach. A neighbour reaching
// into it would be hit as the object is set down.
std::optional<Box> jaw_space(const Box& at, const robot::JawFootprint& jaw) {
  const Eigen::Vector2d over = jaw_overhang(at.size, jaw);
  const bool over_x = over.x() > 0, over_y = over.y() > 0;
  if (!over_x && !over_y) return std::nullopt;
  Box b = at;
  if (over_x) b.size.x() = 2 * (jaw.half_x + kJawMargin);
  if (over_y) b.size.y() = 2 * (jaw.half_y + kJawMargin);
  b.size.z() = jaw.length;
  b.X_WB.translation().z() = at.top_z() + jaw.length / 2;
  return b;
}

// Whether the gripper's jaws, open for `o` set down as `at`, would hang into a taller neighbour
// in `state` with either grip (across the object's x, or a quarter turn round, across its y).
bool jaws_blocked(const SpatialIndex& state, const Box& at, const scene::Object& o, const scene::Scene& scene) {
  for (bool quarter : {false, true}) {
    robot::JawFootprint jaw =
        robot::jaw_footprint(scene.robot().X_FT, quarter ? o.size.y() : o.size.x(), scene.robot().gripper);
    if (quarter) std::swap(jaw.half_x, jaw.half_y);
    const auto jaws = jaw_space(at, jaw);
    if (!jaws || !blocker(state, *jaws, o.name)) return false;
  }
  return true;
}

}  // namespace

SpatialIndex state_after(const Layout& layout, const scene::Scene& scene) {
  SpatialIndex state;
  for (const auto& o : scene.objects()) state.insert(o.name, o.box());
  for (const auto& p : layout.placements) {
    if (const scene::Object* o = scene.find(p.object)) {
      state.erase(p.object);
      state.insert(p.object, o->box_at(p.X_W_to));
    }
  }
  return state;
}

Rect footprint_on(const Surface& s, const Box& b) {
  const Pose X_SW = s.X_WS.inverse();
  Rect r{1e9, 1e9, -1e9, -1e9, ""};
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Vec3 l = X_SW * (b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), 0));
      r.x0 = std::min(r.x0, l.x()); r.x1 = std::max(r.x1, l.x());
      r.y0 = std::min(r.y0, l.y()); r.y1 = std::max(r.y1, l.y());
    }
  }
  return r;
}

NeighbourGap neighbour_gap(const scene::Scene& scene, const std::vector<const scene::Object*>& moving) {
  // How far the jaws hang over the sides of the narrowest moving object, and the lowest top.
  NeighbourGap g;
  g.kept = g.kept_tall = kClearGap;
  g.lowest = moving.empty() ? 0.0 : 1e9;
  double overhang = 0.0;
  for (const auto* o : moving) {
    // The jaws open for the object, across its x (the grip the motions take first).
    const robot::JawFootprint jaw = robot::jaw_footprint(scene.robot().X_FT, o->size.x(), scene.robot().gripper);
    overhang = std::max(overhang, jaw_overhang(o->size, jaw).maxCoeff());
    g.lowest = std::min(g.lowest, o->size.z());
  }
  if (overhang > 0.0) g.kept_tall = std::max(kClearGap, overhang + kJawMargin);
  return g;
}

std::vector<Rect> obstacles_on(const Surface& s, const scene::Object& target, const SpatialIndex& state,
                               const std::vector<const scene::Object*>& moving, const scene::Scene& scene) {
  std::unordered_set<std::string> skip;
  for (const auto* o : moving) skip.insert(o->name);
  const NeighbourGap gap = neighbour_gap(scene, moving);
  skip.insert(target.name);
  const Box top = target.box();
  std::vector<Rect> out;
  const Box* tb = state.find(target.name);
  for (const std::string* n : state.near(tb ? *tb : top)) {
    if (skip.count(*n) || !scene.find(*n)) continue;
    const Box* b = state.find(*n);
    // On the surface: its bottom at or above the top, its footprint over it.
    if (b->bottom_z() < top.top_z() - kRestTol || !footprints_overlap(*b, top)) continue;
    Rect r = footprint_on(s, *b);
    r.name = *n;
    r.gap = gap.for_height(b->top_z() - top.top_z());
    out.push_back(r);
  }
  return out;
}

bool fits_on(const Surface& s, const Eigen::Vector2d& c, double ext_x, double ext_y) {
  constexpr double kTol = 1e-6;
  return std::abs(c.x()) + ext_x / 2 <= s.half_x + kTol && std::abs(c.y()) + ext_y / 2 <= s.half_y + kTol;
}

bool clear_of(const Eigen::Vector2d& c, double ext_x, double ext_y, const std::vector<Rect>& obstacles) {
  for (const auto& r : obstacles) {
    if (c.x() - ext_x / 2 < r.x1 + r.gap && c.x() + ext_x / 2 > r.x0 - r.gap &&
        c.y() - ext_y / 2 < r.y1 + r.gap && c.y() + ext_y / 2 > r.y0 - r.gap) {
      return false;
    }
  }
  return true;
}

std::optional<Eigen::Vector2d> free_spot(const Surface& s, const Eigen::Vector2d& want, double ext_x,
                                         double ext_y, const std::vector<Rect>& obstacles) {
  if (obstacles.size() > kMaxObstacles) return std::nullopt;
  const double rx = s.half_x - ext_x / 2 - kEdgeMargin, ry = s.half_y - ext_y / 2 - kEdgeMargin;
  if (rx < 0 || ry < 0) return std::nullopt;
  std::optional<Eigen::Vector2d> best;
  double best_d = 1e18;
  const int nx = static_cast<int>(rx / kSearchStep), ny = static_cast<int>(ry / kSearchStep);
  for (int i = -nx; i <= nx; ++i) {
    for (int j = -ny; j <= ny; ++j) {
      const Eigen::Vector2d c(i * kSearchStep, j * kSearchStep);
      const double d = (c - want).squaredNorm();
      if (d < best_d && clear_of(c, ext_x, ext_y, obstacles)) {
        best_d = d;
        best = c;
      }
    }
  }
  // The two extremes (flush with the edges) are candidates too: the grid may miss them.
  for (double x : {-rx, rx, want.x()}) {
    for (double y : {-ry, ry, want.y()}) {
      const Eigen::Vector2d c(std::clamp(x, -rx, rx), std::clamp(y, -ry, ry));
      const double d = (c - want).squaredNorm();
      if (d < best_d && clear_of(c, ext_x, ext_y, obstacles)) {
        best_d = d;
        best = c;
      }
    }
  }
  return best;
}

std::optional<Eigen::Vector2d> free_along_edge(const Surface& s, const Eigen::Vector2d& want, double ext_x,
                                               double ext_y, const std::vector<Rect>& obstacles, bool along_x) {
  if (obstacles.size() > kMaxObstacles) return std::nullopt;
  const double r = along_x ? s.half_x - ext_x / 2 - kEdgeMargin : s.half_y - ext_y / 2 - kEdgeMargin;
  if (r < 0) return std::nullopt;
  const double from = along_x ? want.x() : want.y();
  const int n = static_cast<int>(2 * r / kSearchStep) + 1;
  for (int k = 0; k <= n; ++k) {
    for (int sign : {1, -1}) {
      const double u = std::clamp(from + sign * k * kSearchStep, -r, r);
      const Eigen::Vector2d c = along_x ? Eigen::Vector2d(u, want.y()) : Eigen::Vector2d(want.x(), u);
      if (clear_of(c, ext_x, ext_y, obstacles)) return c;
    }
  }
  return std::nullopt;
}

Expected<Site> site_for(const primitives::Task& t, const Surface& s, const Pattern& p, const Layout& layout,
                        const SpatialIndex& state, const scene::Scene& scene) {
  using primitives::Edge;
  Site site;
  site.centre = anchor_centre(s, t.anchor, p.ext_x, p.ext_y);
  site.stated = t.anchor != primitives::Anchor::kCenter || !t.position.empty() || t.beside.has_value();
  if (t.beside) {
    const scene::Object* ref = scene.find(t.beside->object);
    const Box* b = ref ? state.find(ref->name) : nullptr;
    if (!b) return Error(ErrorCode::kNotFound, "There is no object called " + t.beside->object + " to put it beside.");
    // Beside a wall or a tower is beside all of it.
    Rect r = footprint_on(s, *b);
    if (auto st = recognise(layout, scene, ref->name)) {
      for (const auto& n : st->members()) {
        const Rect m = footprint_on(s, *state.find(n));
        r.x0 = std::min(r.x0, m.x0); r.x1 = std::max(r.x1, m.x1);
        r.y0 = std::min(r.y0, m.y0); r.y1 = std::max(r.y1, m.y1);
      }
    }
    // no gap said: room for the gripper's jaws beside a neighbour as tall as what is set down
    double gap = kBesideGap;
    if (t.beside->gap) {
      gap = *t.beside->gap;
    } else if (!t.objects.empty()) {
      std::vector<const scene::Object*> moving;
      for (const auto& n : t.objects) if (const auto* o = scene.find(n)) moving.push_back(o);
      gap = std::max(gap, neighbour_gap(scene, moving).for_height(b->top_z() - s.X_WS.translation().z()));
    }
    const Eigen::Vector2d mid((r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2);
    const std::string& side = t.beside->side;
    site.centre = mid;
    if (side == "left") site.centre.x() = r.x0 - gap - p.ext_x / 2;
    else if (side == "right") site.centre.x() = r.x1 + gap + p.ext_x / 2;
    else if (side == "forward") site.centre.y() = r.y1 + gap + p.ext_y / 2;
    else if (side == "backward") site.centre.y() = r.y0 - gap - p.ext_y / 2;
    else return Error(ErrorCode::kInfeasible, "Beside " + ref->name + " works to its left, right, front or back, not " + side + ".");
  }
  if (t.position.x) site.centre.x() = centre_from_edge(*t.position.x, s.half_x, p.ext_x);
  if (t.position.y) site.centre.y() = centre_from_edge(*t.position.y, s.half_y, p.ext_y);
  return site;
}

double centre_from_edge(const primitives::EdgeOffset& e, double half, double ext) {
  using primitives::Edge;
  const double off = std::max(e.offset, 0.001);  // flush: a millimetre clear of the edge
  if (e.edge == Edge::kLeft || e.edge == Edge::kFront) return -half + off + ext / 2;
  if (e.edge == Edge::kRight || e.edge == Edge::kBack) return half - off - ext / 2;
  return 0.0;
}

Applied commit_pattern(const Layout& layout, const scene::Scene& scene, TaskInfo info,
                       const std::vector<const scene::Object*>& objs, const Pattern& p,
                       const Eigen::Vector2d& c, const Surface& surface, const std::string& message) {
  return commit_pattern(layout, scene, std::move(info), objs, p, c, surface, message, state_after(layout, scene));
}

Applied commit_pattern(const Layout& layout, const scene::Scene& scene, TaskInfo info,
                       const std::vector<const scene::Object*>& objs, const Pattern& p,
                       const Eigen::Vector2d& c, const Surface& surface, const std::string& message,
                       SpatialIndex state, const std::vector<int>& kinds) {
  Applied out{layout, message};
  std::unordered_map<const scene::Object*, int> kind_of;
  for (std::size_t i = 0; i < kinds.size() && i < objs.size(); ++i) kind_of[objs[i]] = kinds[i];
  auto fits_kind = [&](const scene::Object* o, const Slot& sl) {
    auto it = kind_of.find(o);
    return (it == kind_of.end() ? 0 : it->second) == sl.kind;
  };
  const int task = static_cast<int>(out.layout.tasks.size());
  out.layout.tasks.push_back(std::move(info));
  auto pose_for = [&](const scene::Object& o, const Slot& sl) {
    Pose X = pose_on(surface, o, c.x() + sl.x, c.y() + sl.y, sl.yaw, sl.lift);
    X.linear() = nearest_equivalent(X.linear(), o.X_WO.linear());
    return X;
  };
  auto emit = [&](const scene::Object& o, const Slot& sl) {
    Placement pl;
    pl.object = o.name;
    pl.X_W_from = o.X_WO;
    pl.X_W_to = pose_for(o, sl);
    pl.task = task;
    state.erase(o.name);
    state.insert(o.name, o.box_at(pl.X_W_to));
    out.layout.placements.push_back(std::move(pl));
  };
  std::vector<const scene::Object*> left = objs;
  std::vector<bool> done(p.slots.size(), false);
  std::size_t first_open = 0;
  const std::size_t n = std::min(objs.size(), p.slots.size());
  // How many open slots of the level an object now stands in: moving it first frees them.
  auto frees = [&](const scene::Object& o, std::size_t from, double level) {
    const Box* now = state.find(o.name);
    int k = 0;
    for (std::size_t m = from; m < p.slots.size() && p.slots[m].lift <= level + 1e-6; ++m) {
      if (!done[m] && fits_kind(&o, p.slots[m]) && now && boxes_overlap(*now, o.box_at(pose_for(o, p.slots[m])))) ++k;
    }
    return k;
  };
  for (std::size_t filled = 0; filled < n; ++filled) {
    while (first_open < p.slots.size() && done[first_open]) ++first_open;
    // Slots of the same course may be filled in any order; courses go bottom first. Of the
    // objects that can be picked now, the one standing where the most open slots are goes
    // first (into a slot that is free for it), so each move makes room for the next.
    const double level = p.slots[first_open].lift;
    std::vector<std::pair<int, std::size_t>> order;  // (slots it frees, index in left)
    for (std::size_t i = 0; i < left.size(); ++i) {
      if (!covered(state, left[i]->name)) order.emplace_back(frees(*left[i], first_open, level), i);
    }
    // Then the lower objects: one set down beside a lower neighbour keeps the gripper's jaws
    // above it, while the jaws of a narrow object would hang into a taller one.
    auto height = [&](std::size_t i) { return left[i]->size.z(); };
    std::stable_sort(order.begin(), order.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first > b.first;
      return height(a.second) < height(b.second) - kRestTol;
    });
    bool placed = false;
    for (const auto& pick : order) {
      const std::size_t i = pick.second;
      const scene::Object& o = *left[i];
      for (std::size_t k = first_open; k < p.slots.size() && !placed; ++k) {
        if (done[k]) continue;
        if (p.slots[k].lift > level + 1e-6) break;
        if (!fits_kind(&o, p.slots[k])) continue;
        const Box at = o.box_at(pose_for(o, p.slots[k]));
        if (blocker(state, at, o.name)) continue;
        if (jaws_blocked(state, at, o, scene)) continue;
        emit(o, p.slots[k]);
        left.erase(left.begin() + static_cast<std::ptrdiff_t>(i));
        done[k] = true;
        placed = true;
      }
      if (placed) break;
    }
    if (!placed) {
      // No order works from here: lay the rest as listed, and let the layout check say why.
      for (std::size_t k = 0; k < p.slots.size() && !left.empty(); ++k) {
        if (done[k]) continue;
        auto it = std::find_if(left.begin(), left.end(), [&](const scene::Object* o) { return fits_kind(o, p.slots[k]); });
        if (it == left.end()) continue;
        emit(**it, p.slots[k]);
        left.erase(it);
      }
      break;
    }
  }
  return out;
}

}  // namespace mortar::plan::internal
