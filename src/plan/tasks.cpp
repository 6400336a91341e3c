#include "tasks.hpp"

#include <algorithm>
#include <cmath>

#include "supply.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Along;
using primitives::Anchor;

constexpr double kMaxEvenPitch = 0.20;  // [m] "evenly spaced" spreads no wider, leaving room to refine
constexpr double kMinGap = 0.005;       // [m] least gap left between objects side by side
constexpr double kPlaceGap = 0.02;      // [m] gap between objects put down together

// One object's slot: local centre, heading and height of its bottom above the surface.
struct Slot {
  double x, y, yaw, lift;
};

Expected<const scene::Object*> target_of(const scene::Scene& scene, const std::string& name) {
  const scene::Object* t = scene.find(name);
  if (!t) return Error(ErrorCode::kNotFound, "There is no object called " + name + " in the scene.");
  return t;
}

// Appends one task's placements: each object from where it is now to its slot.
Applied commit(const Layout& layout, const scene::Scene& scene, TaskInfo info,
               const std::vector<const scene::Object*>& objs, const std::vector<Slot>& slots,
               const Surface& surface, const std::string& message) {
  Applied out{layout, message};
  const int task = static_cast<int>(out.layout.tasks.size());
  out.layout.tasks.push_back(std::move(info));
  for (std::size_t i = 0; i < objs.size(); ++i) {
    Placement p;
    p.object = objs[i]->name;
    p.X_W_from = objs[i]->X_WO;
    p.X_W_to = pose_on(surface, *objs[i], slots[i].x, slots[i].y, slots[i].yaw, slots[i].lift);
    p.X_W_to.linear() = nearest_equivalent(p.X_W_to.linear(), p.X_W_from.linear());
    p.task = task;
    out.layout.placements.push_back(std::move(p));
  }
  (void)scene;
  return out;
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

}  // namespace

Expected<Applied> expand(const Layout& layout, const primitives::Wall& w, const scene::Scene& scene) {
  auto target = target_of(scene, w.target);
  if (!target) return target.error();
  if (w.layers <= 0 || w.per_layer <= 0) {
    return Error(ErrorCode::kInfeasible, "A wall given by its height or length is not supported yet: say how many courses and how many bricks a course.");
  }
  const int n = w.layers * w.per_layer;
  const std::string what = "a wall of " + std::to_string(w.layers) + " × " + std::to_string(w.per_layer);
  auto objs = take_supply(layout, scene, w.source, w.object_type, n, what);
  if (!objs) return objs.error();
  const Vec3 size = max_size(*objs);
  const double L = size.x(), W = size.y(), H = size.z();
  const double pitch = L + w.joint_gap;
  const bool running = w.bond == primitives::Bond::kRunning && w.layers > 1;
  const double ext_u = w.per_layer * L + (w.per_layer - 1) * w.joint_gap + (running ? pitch / 2 : 0);
  const Surface s = top_surface(**target);
  const Eigen::Vector2d ext = to_local(w.along, ext_u, W).cwiseAbs();
  const Eigen::Vector2d c = anchor_centre(s, w.anchor, ext.x(), ext.y());
  const double yaw = w.along == Along::kLeftRight ? 0.0 : kPi / 2;
  std::vector<Slot> slots;
  for (int k = 0; k < w.layers; ++k) {  // bottom course first: the build order
    const double shift = (running && k % 2 == 1) ? pitch / 2 : 0.0;
    for (int i = 0; i < w.per_layer; ++i) {
      const double u = -ext_u / 2 + shift + L / 2 + i * pitch;
      const Eigen::Vector2d p = c + to_local(w.along, u, 0.0);
      slots.push_back({p.x(), p.y(), yaw, k * H});
    }
  }
  const std::string type = kind_of(*objs);
  const std::string summary = "a " + std::to_string(w.layers) + "-layer wall of " + count_of(n, type) +
                              " on " + w.target;
  return commit(layout, scene, {"WALL", w.source, w.target, summary}, *objs, slots, s,
                "Planned " + summary);
}

Expected<Applied> expand(const Layout& layout, const primitives::Grid& g, const scene::Scene& scene) {
  auto target = target_of(scene, g.target);
  if (!target) return target.error();
  const int n = g.rows * g.columns;
  auto objs = take_supply(layout, scene, g.source, g.object_type, n,
                          "a " + std::to_string(g.rows) + " × " + std::to_string(g.columns) + " grid");
  if (!objs) return objs.error();
  const Vec3 size = max_size(*objs);
  const double px = size.x() + g.gap, py = size.y() + g.gap;
  const double ext_x = g.columns * size.x() + (g.columns - 1) * g.gap;
  const double ext_y = g.rows * size.y() + (g.rows - 1) * g.gap;
  const Surface s = top_surface(**target);
  const Eigen::Vector2d c = anchor_centre(s, g.anchor, ext_x, ext_y);
  std::vector<Slot> slots;
  for (int r = 0; r < g.rows; ++r) {  // front row first
    for (int col = 0; col < g.columns; ++col) {
      slots.push_back({c.x() - ext_x / 2 + size.x() / 2 + col * px,
                       c.y() - ext_y / 2 + size.y() / 2 + r * py, 0.0, 0.0});
    }
  }
  const std::string summary = "a " + std::to_string(g.rows) + " × " + std::to_string(g.columns) +
                              " grid of " + count_of(n, kind_of(*objs)) + " on " + g.target;
  return commit(layout, scene, {"GRID", g.source, g.target, summary}, *objs, slots, s,
                "Planned " + summary);
}

Expected<Applied> expand(const Layout& layout, const primitives::Linear& l, const scene::Scene& scene) {
  auto target = target_of(scene, l.target);
  if (!target) return target.error();
  auto objs = take_supply(layout, scene, l.source, l.object_type, l.count,
                          "a row of " + std::to_string(l.count));
  if (!objs) return objs.error();
  const Vec3 size = max_size(*objs);
  const std::string type = kind_of(*objs);
  // parallel: long sides side by side, so each object's width runs along the row.
  const double w_along = l.parallel ? size.y() : size.x();
  const double w_across = l.parallel ? size.x() : size.y();
  const Surface s = top_surface(**target);
  const double room = 2 * (l.along == Along::kLeftRight ? s.half_x : s.half_y) - 2 * kEdgeMargin;
  double pitch = 0.0;
  if (l.count > 1) {
    if (l.spacing_kind == primitives::Spacing::kFixed) {
      pitch = l.spacing;
      if (pitch < w_along + 1e-4) {
        return Error(ErrorCode::kInfeasible,
                     plural(type, 2) + " " + metres(w_along) + " wide cannot stand " + metres(pitch) +
                         " apart centre to centre: they would overlap. Use at least " +
                         metres(w_along + kMinGap) + ".").about(l.target);
      }
    } else {
      pitch = std::min(kMaxEvenPitch, (room - w_along) / (l.count - 1));
      if (pitch < w_along + kMinGap) {
        const double need = (l.count - 1) * (w_along + kMinGap) + w_along;
        return Error(ErrorCode::kInfeasible,
                     "A row of " + count_of(l.count, type) + " needs " + metres(need) + " along " +
                         l.target + ", which has only " + metres(room) + ". Ask for fewer " +
                         plural(type, 2) + ".").about(l.target);
      }
    }
  }
  const double ext_u = (l.count - 1) * pitch + w_along;
  const Eigen::Vector2d ext = to_local(l.along, ext_u, w_across).cwiseAbs();
  const Eigen::Vector2d c = anchor_centre(s, l.anchor, ext.x(), ext.y());
  // The row starts at the edge it is anchored to and grows away from it.
  const bool from_far_end = (l.along == Along::kLeftRight &&
                             (l.anchor == Anchor::kRightEdge || l.anchor == Anchor::kFrontRightCorner ||
                              l.anchor == Anchor::kBackRightCorner || l.anchor == Anchor::kRightSide)) ||
                            (l.along == Along::kFrontBack &&
                             (l.anchor == Anchor::kBackEdge || l.anchor == Anchor::kBackLeftCorner ||
                              l.anchor == Anchor::kBackRightCorner || l.anchor == Anchor::kBackSide));
  const double base_yaw = l.along == Along::kLeftRight ? 0.0 : kPi / 2;
  const double yaw = base_yaw + (l.parallel ? kPi / 2 : 0.0);
  std::vector<Slot> slots;
  for (int i = 0; i < l.count; ++i) {
    const int k = from_far_end ? l.count - 1 - i : i;
    const Eigen::Vector2d p = c + to_local(l.along, -ext_u / 2 + w_along / 2 + k * pitch, 0.0);
    slots.push_back({p.x(), p.y(), yaw, 0.0});
  }
  std::string summary = "a row of " + count_of(l.count, type) + " on " + l.target;
  if (l.count > 1) summary += ", " + metres(pitch) + " apart";
  return commit(layout, scene, {"LINEAR", l.source, l.target, summary}, *objs, slots, s,
                "Planned " + summary);
}

Expected<Applied> expand(const Layout& layout, const primitives::Stack& st, const scene::Scene& scene) {
  auto target = target_of(scene, st.target);
  if (!target) return target.error();
  if (st.count <= 0) {
    return Error(ErrorCode::kInfeasible, "A stack given by its height is not supported yet: say how many objects.");
  }
  auto objs = take_supply(layout, scene, st.source, st.object_type, st.count,
                          "a stack of " + std::to_string(st.count));
  if (!objs) return objs.error();
  const Surface s = top_surface(**target);
  const Vec3 size = max_size(*objs);
  const Eigen::Vector2d c = anchor_centre(s, st.anchor, size.x(), size.y());
  std::vector<Slot> slots;
  double lift = 0.0;
  for (const auto* o : *objs) {
    slots.push_back({c.x(), c.y(), 0.0, lift});
    lift += o->size.z();
  }
  const std::string summary = "a stack of " + count_of(st.count, kind_of(*objs)) + " on " + st.target;
  return commit(layout, scene, {"STACK", st.source, st.target, summary}, *objs, slots, s,
                "Planned " + summary);
}

}  // namespace mortar::plan::internal
