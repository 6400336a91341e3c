// PLACE: named objects (or a count from a source) onto a target, on top of another object,
// or beside one.
#include <algorithm>
#include <cmath>
#include <optional>

#include "mortar/core/words.hpp"
#include "mortar/scene/frames.hpp"
#include "arrange.hpp"
#include "supply.hpp"
#include "surface.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

constexpr double kBesideGap = 0.02;  // [m] between an object and the one it is put next to

// Where an object is in the plan so far (its planned place, else where the scene has it).
Pose current_pose(const Layout& layout, const scene::Object& o) {
  const int i = layout.index_of(o.name);
  return i < 0 ? o.X_WO : layout.placements[static_cast<std::size_t>(i)].X_W_to;
}

// The rectangle ext_x × ext_y at local centre c, slid toward the middle of the surface 5 mm at a
// time until it keeps clear of every object standing on `table` that is not `moving` (1 cm, or
// room for the gripper's jaws beside a taller one: neighbour_gap): the
// place asked for, or the nearest free one in that direction ("the back right corner" with a
// block in it). Unchanged when nothing is in the way or no free place is found.
std::optional<Eigen::Vector2d> clear_spot(const Layout& base, const scene::Scene& scene, const scene::Object& table,
                                          const Surface& s, const Eigen::Vector2d& c, double ext_x, double ext_y,
                                          const std::vector<const scene::Object*>& moving) {
  const Pose X_SW = s.X_WS.inverse();
  const Vec3 ux = s.X_WS.linear().col(0), uy = s.X_WS.linear().col(1);
  struct Rect { double x, y, hx, hy, gap; };
  const NeighbourGap gap = neighbour_gap(scene, moving);
  std::vector<Rect> in_way;
  for (const auto& o : scene.objects()) {
    if (o.name == table.name || std::find(moving.begin(), moving.end(), &o) != moving.end()) continue;
    const Box b = o.box_at(current_pose(base, o));
    if (b.top_z() < s.X_WS.translation().z() + 1e-3 || b.bottom_z() > s.X_WS.translation().z() + 0.5) continue;
    const Vec3 l = X_SW * b.centre();
    if (std::abs(l.x()) > s.half_x || std::abs(l.y()) > s.half_y) continue;
    in_way.push_back({l.x(), l.y(), b.half_extent_along(ux), b.half_extent_along(uy),
                      gap.for_height(b.top_z() - s.X_WS.translation().z())});
  }
  constexpr double kStep = 0.005;
  auto clear = [&](const Eigen::Vector2d& q) {
    for (const auto& r : in_way) {
      if (std::abs(q.x() - r.x) < ext_x / 2 + r.hx + r.gap && std::abs(q.y() - r.y) < ext_y / 2 + r.hy + r.gap) return false;
    }
    return true;
  };
  if (clear(c)) return c;
  const Eigen::Vector2d d((c.x() > 1e-6) ? -1.0 : (c.x() < -1e-6 ? 1.0 : 0.0), (c.y() > 1e-6) ? -1.0 : (c.y() < -1e-6 ? 1.0 : 0.0));
  // toward the middle: along x, along y, then both (the corner's nearest free place first);
  // from the middle itself, every way, the nearest free place first
  std::vector<Eigen::Vector2d> ways = {Eigen::Vector2d(d.x(), 0), Eigen::Vector2d(0, d.y()), d};
  if (d.isZero()) ways = {{0, -1}, {0, 1}, {-1, 0}, {1, 0}, {-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
  for (int k = 1; k * kStep <= std::max(s.half_x, s.half_y); ++k) {
    for (const Eigen::Vector2d& way : ways) {
      const Eigen::Vector2d q = c + way * k * kStep;
      if (q != c && std::abs(q.x()) + ext_x / 2 <= s.half_x && std::abs(q.y()) + ext_y / 2 <= s.half_y && clear(q)) return q;
    }
  }
  return std::nullopt;
}

// The object an arrangement involving `o` stands on, for the default reference frame.
std::string support_in_plan(const Layout& layout, const scene::Scene& scene, const std::string& o) {
  const int i = layout.index_of(o);
  if (i >= 0) return layout.tasks[static_cast<std::size_t>(layout.placements[static_cast<std::size_t>(i)].task)].target;
  const auto chain = scene.support_chain(o);
  return chain.empty() ? std::string() : chain.back();
}

// "to the left of", "behind", "north of": how a side reads in a sentence.
std::string side_phrase(const std::string& side) {
  if (side == "left" || side == "right") return "to the " + side + " of";
  if (side == "forward") return "behind";
  if (side == "backward") return "in front of";
  if (side == "up") return "above";
  if (side == "down") return "below";
  return side + " of";
}

bool is_table_like(const scene::Scene& scene, const scene::Object& o) {
  return scene.support_of(o.name).empty() || o.type == "table";
}

// The object `r` names among what the task `r.back` tasks before placed: by order, or the one
// furthest toward a side of the table that task stands on.
Expected<std::string> placed_name(const Layout& layout, const primitives::PlacedRef& r, const scene::Scene& scene) {
  const int task = static_cast<int>(layout.tasks.size()) - r.back;
  std::vector<const Placement*> placed;
  for (const auto& q : layout.placements) {
    if (q.task == task) placed.push_back(&q);
  }
  if (task < 0 || placed.empty()) {
    return Error(ErrorCode::kInfeasible, "There is nothing placed before this step for it to go on or beside.");
  }
  if (r.which.empty()) {
    if (r.index > static_cast<int>(placed.size())) {
      return Error(ErrorCode::kInfeasible, "The step before placed only " + std::to_string(placed.size()) +
                                               " objects, not " + std::to_string(r.index) + ".");
    }
    return placed[static_cast<std::size_t>(r.index - 1)]->object;
  }
  if (r.which == "first") return placed.front()->object;
  if (r.which == "last") return placed.back()->object;
  if (r.which == "middle") return placed[placed.size() / 2]->object;
  const std::string word = r.which == "front" ? "backward" : r.which == "back" ? "forward" : r.which;
  const std::string& table = layout.tasks[static_cast<std::size_t>(task)].target;
  auto d = scene::direction_in_world(scene, table.empty() ? std::string(scene::kWorldFrame) : table, word);
  if (!d) return d.error();
  const Placement* best = placed.front();
  for (const auto* q : placed) {
    if (q->X_W_to.translation().dot(*d) > best->X_W_to.translation().dot(*d) + 1e-6) best = q;
  }
  return best->object;
}

}  // namespace

Expected<Applied> expand(const Layout& layout, const primitives::Place& p, const scene::Scene& scene) {
  if (p.on_top_of_placed || p.next_to_placed) {
    // "then one on top of the last one": the name the step before chose
    primitives::Place q = p;
    auto name = placed_name(layout, p.on_top_of_placed ? *p.on_top_of_placed : *p.next_to_placed, scene);
    if (!name) return name.error();
    (p.on_top_of_placed ? q.on_top_of : q.next_to) = *name;
    q.on_top_of_placed.reset();
    q.next_to_placed.reset();
    return expand(layout, q, scene);
  }
  // "next to it" without a side: the first side with room, trying right, left, behind, in front.
  if (!p.next_to.empty() && p.side.empty()) {
    std::optional<Expected<Applied>> first;
    for (const char* side : {"right", "left", "forward", "backward"}) {
      primitives::Place q = p;
      q.side = side;
      auto r = expand(layout, q, scene);
      if (r && check_layout(r->layout, scene)) return r;
      if (!first) first = std::move(r);
    }
    return std::move(*first);
  }
  std::string on_top = p.on_top_of;
  if (on_top.empty() && !p.target.empty()) {
    const scene::Object* t = scene.find(p.target);
    if (t && !is_table_like(scene, *t)) on_top = p.target;  // "put brick_1 on brick_2"
  }
  // The objects to move, in order.
  std::vector<const scene::Object*> objs;
  Layout base = layout;
  if (!p.objects.empty()) {
    for (const auto& n : p.objects) objs.push_back(scene.find(n));
  } else {
    const std::string what = "putting down " + std::to_string(std::max(1, p.count));
    primitives::Task pick = p;
    // Onto a pile: from any other holder, never the table the pile stands on; only when no
    // other holder has any, the loose ones beside it there (never the pile itself).
    const std::string table = on_top.empty() ? std::string() : support_in_plan(layout, scene, on_top);
    if (pick.source.empty() && !table.empty()) pick.target = table;
    // what the plan already placed stays where it was put ("a grey brick on each of them")
    for (const auto& q : layout.placements) pick.exclude.push_back(q.object);
    auto taken = choose_objects(layout, scene, pick, std::max(1, p.count), what);
    if (!taken && p.source.empty() && !table.empty()) {
      pick.source = table;
      pick.target.clear();
      for (std::string n = on_top; !n.empty() && n != table; n = scene.support_of(n)) pick.exclude.push_back(n);
      for (const auto& n : scene.supported_by(on_top)) pick.exclude.push_back(n);
      if (auto loose = choose_objects(layout, scene, pick, std::max(1, p.count), what)) taken = std::move(loose);
    }
    if (!taken) return taken.error();
    objs = taken->objects;
  }
  for (const auto* o : objs) {
    if (o == nullptr) return Error(ErrorCode::kNotFound, "An object to place is not in the scene.");
    if (o->name == p.target || o->name == p.on_top_of || o->name == p.next_to) {
      return Error(ErrorCode::kInfeasible, o->name + " cannot be put on or beside itself.").about(o->name);
    }
  }
  // Re-placing an object that the plan already moves replaces its earlier placement.
  for (const auto* o : objs) {
    const int i = base.index_of(o->name);
    if (i >= 0) base.placements.erase(base.placements.begin() + i);
  }

  Applied out{base, ""};
  TaskInfo info{"PLACE", p.source, "", ""};
  std::vector<Pose> poses;
  if (!on_top.empty() || !p.next_to.empty()) {
    const scene::Object* ref = scene.find(on_top.empty() ? p.next_to : on_top);
    const Pose X_ref = current_pose(base, *ref);
    const Box ref_box = ref->box_at(X_ref);
    info.target = support_in_plan(base, scene, ref->name);
    if (!on_top.empty()) {
      double bottom = ref_box.top_z();
      for (const auto* o : objs) {
        Pose X = make_pose(Vec3(X_ref.translation().x(), X_ref.translation().y(),
                                bottom + o->size.z() / 2), rot_z(yaw_of(X_ref.linear())));
        bottom += o->size.z();
        poses.push_back(X);
      }
      info.summary = "on top of " + ref->name;
    } else {
      // Compass words are the world's; the others are the support's (CONTRACT §2).
      const bool compass = !scene::word_vector("object", p.side);
      const std::string frame = info.target.empty() || compass ? std::string(scene::kWorldFrame) : info.target;
      auto d = scene::direction_in_world(scene, frame, p.side);
      if (!d) return d.error();
      double reach_out = ref_box.half_extent_along(*d);
      for (const auto* o : objs) {
        const Box ob = o->box_at(make_pose(Vec3::Zero(), rot_z(yaw_of(X_ref.linear()))));
        const double h = ob.half_extent_along(*d);
        const Vec3 c = X_ref.translation() + *d * (reach_out + p.gap.value_or(kBesideGap) + h);
        poses.push_back(make_pose(Vec3(c.x(), c.y(), ref_box.bottom_z() + o->size.z() / 2),
                                  rot_z(yaw_of(X_ref.linear()))));
        reach_out += p.gap.value_or(kBesideGap) + 2 * h;
      }
      info.summary = side_phrase(p.side) + " " + ref->name;
    }
  } else {
    const scene::Object* t = scene.find(p.target);
    info.target = t->name;
    const Surface s = top_surface(*t);
    // Several objects go down side by side, in as few rows as the table's width allows, as one
    // rectangle at the anchor.
    double L = 0, W = 0;
    for (const auto* o : objs) {
      L = std::max(L, o->size.x());
      W = std::max(W, o->size.y());
    }
    const int n = static_cast<int>(objs.size());
    // A "side" anchor has only that half of the table.
    using primitives::Anchor;
    const bool half_x = p.anchor == Anchor::kLeftSide || p.anchor == Anchor::kRightSide;
    const bool half_y = p.anchor == Anchor::kFrontSide || p.anchor == Anchor::kBackSide;
    const double room_x = (half_x ? s.half_x : 2 * s.half_x) - 2 * kEdgeMargin;
    const double room_y = (half_y ? s.half_y : 2 * s.half_y) - 2 * kEdgeMargin;
    const int fit = std::max(1, static_cast<int>((room_x + kBesideGap) / (L + kBesideGap)));
    int cols = std::min(n, fit);
    int rows = (n + cols - 1) / cols;
    double ext_x = cols * L + (cols - 1) * kBesideGap, ext_y = rows * W + (rows - 1) * kBesideGap;
    if (ext_y > room_y + 1e-9) {
      return Error(ErrorCode::kInfeasible,
                   std::to_string(n) + " " + plural(objs.front()->type, n) + " do not fit on " +
                       (half_x || half_y ? "that half of " : "") + t->name +
                       " side by side: they need " + metres(ext_x) + " by " + metres(ext_y) +
                       ". Ask for fewer, or stack them.").about(t->name);
    }
    Eigen::Vector2d c = anchor_centre(s, p.anchor, ext_x, ext_y);
    std::string shifted;
    // "10 cm in from the back edge": a stated offset wins over the anchor, as for patterns
    if (p.position.x) c.x() = centre_from_edge(*p.position.x, s.half_x, ext_x);
    if (p.position.y) c.y() = centre_from_edge(*p.position.y, s.half_y, ext_y);
    if (!p.position.x && !p.position.y) {
      // "…, then two noggins at the right end" where studs lie already: the rectangle where it
      // keeps clear of them, or else fewer side by side (more rows) where that keeps clear
      auto spot = clear_spot(base, scene, *t, s, c, ext_x, ext_y, objs);
      for (int k = cols - 1; !spot && k >= 1; --k) {
        const int r = (n + k - 1) / k;
        const double ex = k * L + (k - 1) * kBesideGap, ey = r * W + (r - 1) * kBesideGap;
        if (ey > room_y + 1e-9) break;
        if (auto q = clear_spot(base, scene, *t, s, anchor_centre(s, p.anchor, ex, ey), ex, ey, objs)) {
          spot = q, cols = k, rows = r, ext_x = ex, ext_y = ey;
        }
      }
      if (spot) {
        // said, not silent: how far from the place asked, and why
        const double moved = (*spot - c).norm();
        if (moved > 1e-3)
          shifted = ", " + std::to_string(static_cast<int>(std::lround(moved * 1000))) + " mm off " +
                    (p.anchor == Anchor::kCenter ? "the middle of " + t->name : std::string("that place")) +
                    " to keep clear of what stands there";
        c = *spot;
      }
    }
    // The rows as a pattern, so that objects taken from this table go in an order that works
    // (each spot free when it is filled, the gripper's jaws clear of taller neighbours).
    Pattern pattern;
    pattern.ext_x = ext_x;
    pattern.ext_y = ext_y;
    for (int i = 0; i < n; ++i) {
      const int r = i / cols, k = i % cols;
      pattern.slots.push_back({-ext_x / 2 + L / 2 + k * (L + kBesideGap), -ext_y / 2 + W / 2 + r * (W + kBesideGap), 0.0, 0.0});
    }
    info.target = t->name;
    info.summary = "on " + t->name;
    Applied laid = commit_pattern(base, scene, info, objs, pattern, c, s, "");
    std::vector<std::string> names;
    for (std::size_t i = base.placements.size(); i < laid.layout.placements.size(); ++i) {
      names.push_back(laid.layout.placements[i].object);
    }
    laid.layout.tasks.back().summary = and_list(names) + " " + info.summary;
    laid.message = "Planned to put " + laid.layout.tasks.back().summary + shifted;
    return laid;
  }
  const int task = static_cast<int>(out.layout.tasks.size());
  std::vector<std::string> names;
  for (std::size_t i = 0; i < objs.size(); ++i) {
    Placement pl;
    pl.object = objs[i]->name;
    pl.X_W_from = objs[i]->X_WO;
    pl.X_W_to = poses[i];
    pl.X_W_to.linear() = nearest_equivalent(pl.X_W_to.linear(), pl.X_W_from.linear());
    pl.task = task;
    out.layout.placements.push_back(std::move(pl));
    names.push_back(objs[i]->name);
  }
  info.summary = and_list(names) + " " + info.summary;
  out.message = "Planned to put " + info.summary;
  out.layout.tasks.push_back(std::move(info));
  return out;
}

}  // namespace mortar::plan::internal
