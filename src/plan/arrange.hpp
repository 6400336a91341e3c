#pragma once
// Laying a pattern on a surface: where its footprint goes (a stated edge offset per axis, an
// anchor, beside another object, or the free space nearest the default), whether it fits, and
// which object fills which slot in an order that works when the objects come from the same
// surface (every slot free when it is filled, nothing picked from under another object).
#include <optional>
#include <string>
#include <vector>

#include "mortar/plan/planner.hpp"
#include "spatial_index.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

// One object's slot relative to the pattern's footprint centre: heading, bottom above the
// surface.
// `kind` says which objects may fill it (see commit_pattern's `kinds`; 0 when all are alike).
struct Slot {
  double x, y, yaw, lift;
  int kind = 0;
};

// A pattern in its own frame: slots in build order (bottom first) and the footprint.
struct Pattern {
  std::vector<Slot> slots;
  double ext_x = 0.0, ext_y = 0.0;  // [m] footprint on the surface's axes
};

// A rectangle on the surface (its frame), e.g. an object standing there.
struct Rect {
  double x0, y0, x1, y1;
  std::string name;
  double gap = 0.01;  // [m] what a footprint laid beside it keeps clear of it
};

// The scene as the plan so far leaves it.
SpatialIndex state_after(const Layout& layout, const scene::Scene& scene);

// The footprint of a box on the surface.
Rect footprint_on(const Surface& s, const Box& b);

// The gap a footprint of `moving` keeps from a standing object: kept_tall from one whose top is
// higher than `lowest` above the surface (as tall as the lowest moving object): wide enough for
// the gripper's jaws where they hang over the sides of what they hold; else `kept`.
struct NeighbourGap {
  double lowest = 0.0;
  double kept = 0.01, kept_tall = 0.01;  // [m]
  double for_height(double above_surface) const { return above_surface > lowest - 0.002 ? kept_tall : kept; }
};
NeighbourGap neighbour_gap(const scene::Scene& scene, const std::vector<const scene::Object*>& moving);

// Objects standing on the target in `state` that the task does not move: they stay in the way.
// One as tall as the lowest moving object keeps the gripper's jaws clear, where they hang over
// the sides of what they hold.
std::vector<Rect> obstacles_on(const Surface& s, const scene::Object& target, const SpatialIndex& state,
                               const std::vector<const scene::Object*>& moving, const scene::Scene& scene);

// Where the footprint centre goes: per axis the stated edge offset, else the anchor; `beside`
// puts it next to that object. `note` says what was decided that the user did not say.
struct Site {
  Eigen::Vector2d centre{0, 0};
  bool stated = false;  // the user said where (position, a non-default anchor, beside)
};
Expected<Site> site_for(const primitives::Task& t, const Surface& s, const Pattern& p, const Layout& layout,
                        const SpatialIndex& state, const scene::Scene& scene);

// True when the footprint at `c` lies on the surface (edge margin aside).
bool fits_on(const Surface& s, const Eigen::Vector2d& c, double ext_x, double ext_y);

// The centre, along one axis of a surface of half size `half`, of a footprint `ext` long that
// keeps the stated clear distance from the stated edge ("10 cm in from the back edge").
double centre_from_edge(const primitives::EdgeOffset& e, double half, double ext);

// The free centre nearest `want` where the footprint lies on the surface and clear of the
// obstacles (with a small gap), if any.
std::optional<Eigen::Vector2d> free_spot(const Surface& s, const Eigen::Vector2d& want, double ext_x,
                                         double ext_y, const std::vector<Rect>& obstacles);

// A footprint said to be at one edge ("along the front edge"): the free centre nearest `want`
// that keeps its coordinate across that edge and slides only along it (x when `along_x`).
std::optional<Eigen::Vector2d> free_along_edge(const Surface& s, const Eigen::Vector2d& want, double ext_x,
                                               double ext_y, const std::vector<Rect>& obstacles, bool along_x);

// True when the footprint at `c` is clear of every obstacle.
bool clear_of(const Eigen::Vector2d& c, double ext_x, double ext_y, const std::vector<Rect>& obstacles);

// Appends one task's placements: objects to slots (centre `c`), each slot filled by an object
// that can be picked then and is not in its way, in build order. `state` is
// state_after(layout, scene), handed over so it is built once. `kinds` (one per object, or
// empty: all alike) keeps each object to the slots of its kind (whole bricks, halves, a lintel).
Applied commit_pattern(const Layout& layout, const scene::Scene& scene, TaskInfo info,
                       const std::vector<const scene::Object*>& objs, const Pattern& p,
                       const Eigen::Vector2d& c, const Surface& surface, const std::string& message,
                       SpatialIndex state, const std::vector<int>& kinds = {});
// The same, building the state itself.
Applied commit_pattern(const Layout& layout, const scene::Scene& scene, TaskInfo info,
                       const std::vector<const scene::Object*>& objs, const Pattern& p,
                       const Eigen::Vector2d& c, const Surface& surface, const std::string& message);

}  // namespace mortar::plan::internal
