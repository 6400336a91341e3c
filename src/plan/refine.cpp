#include "refine.hpp"

#include <algorithm>
#include <cmath>

#include "carry.hpp"
#include "mortar/scene/frames.hpp"
#include "move_fit.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

namespace {

// Makes sure every selected object has a placement (objects not yet planned are picked up
// where they stand and put down again), and returns their indices.
std::vector<std::size_t> ensure_placed(Layout& layout, const std::vector<std::string>& names,
                                       const scene::Scene& scene) {
  std::vector<std::size_t> idx;
  for (const auto& n : names) {
    int i = layout.index_of(n);
    if (i < 0) {
      const scene::Object* o = scene.find(n);
      const auto chain = scene.support_chain(n);
      TaskInfo info{"MOVE", "", chain.empty() ? std::string() : chain.back(), n + " moved in place"};
      layout.tasks.push_back(info);
      Placement p{n, o->X_WO, o->X_WO, static_cast<int>(layout.tasks.size()) - 1};
      layout.placements.push_back(p);
      i = static_cast<int>(layout.placements.size()) - 1;
    }
    idx.push_back(static_cast<std::size_t>(i));
  }
  return idx;
}

// Objects moved where they stand ("move the wall 80 cm to the right") go leading end first,
// so none is set down where a neighbour still stands; of one column, the top one first, as
// it must be picked first. `first` is where the placements added for the move begin.
void order_moved_in_place(Layout& layout, std::size_t first, const Vec3& shift) {
  if (first >= layout.placements.size() || shift.norm() < 1e-9) return;
  const Vec3 d = shift.normalized();
  auto key = [&](const Placement& p) {
    return std::make_pair(std::lround(-1000.0 * p.X_W_from.translation().dot(d)),
                          std::lround(-1000.0 * p.X_W_from.translation().z()));
  };
  std::stable_sort(layout.placements.begin() + static_cast<std::ptrdiff_t>(first), layout.placements.end(),
                   [&](const Placement& a, const Placement& b) { return key(a) < key(b); });
}

// The selected objects and the standing bases the plan set them on (carry.hpp), placed.
std::vector<std::size_t> ensure_placed_with_bases(Layout& layout, const std::vector<std::string>& names,
                                                  const scene::Scene& scene, std::vector<std::string>& bases) {
  bases = carried_bases(layout, names, scene);
  std::vector<std::string> all = names;
  all.insert(all.end(), bases.begin(), bases.end());
  return ensure_placed(layout, all, scene);
}

// "(with block_6, which it stands on)": the bases carried along, said.
std::string carried_words(const std::vector<std::string>& bases) {
  if (bases.empty()) return "";
  std::string names;
  for (std::size_t k = 0; k < bases.size(); ++k) names += (k == 0 ? "" : k + 1 == bases.size() ? " and " : ", ") + bases[k];
  return " (with " + names + ", which " + (bases.size() == 1 ? "it stands" : "they stand") + " on)";
}

// What the selection stands on: the default reference frame (CONTRACT §2). A target that is
// itself one of the moved pieces (the base of a tower) gives way to what it stands on.
std::string default_frame(const Layout& layout, const std::vector<std::size_t>& idx) {
  for (std::size_t i : idx) {
    const TaskInfo* t = &layout.tasks[static_cast<std::size_t>(layout.placements[i].task)];
    for (int depth = 0; depth < 8 && !t->target.empty(); ++depth) {
      const int under = layout.index_of(t->target);
      if (under < 0) break;
      t = &layout.tasks[static_cast<std::size_t>(layout.placements[static_cast<std::size_t>(under)].task)];
    }
    if (!t->target.empty()) return t->target;
  }
  return std::string(scene::kWorldFrame);
}

std::string group_name(const primitives::Selection& sel, std::size_t n, const Layout& layout,
                       const std::vector<std::size_t>& idx) {
  using By = primitives::Selection::By;
  if (sel.by == By::kObjects && n == 1) return layout.placements[idx[0]].object;
  std::string what = sel.by == By::kTask
                         ? (sel.task == "WALL" ? "the wall" : sel.task == "GRID" ? "the grid"
                            : sel.task == "LINEAR" ? "the row" : sel.task == "STACK" ? "the stack"
                            : "the placed objects")
                         : "the selection";
  if (sel.by == By::kType) what = "the " + sel.type + (sel.type.back() == 's' ? "" : "s");
  if (sel.by == By::kAll) what = "everything";
  if (sel.by == By::kPart) {
    const std::string which = !sel.side.empty() ? sel.side : sel.end;
    what = "the " + which + (sel.half ? " half" : sel.count == 1 ? " one" : " " + std::to_string(sel.count));
  }
  return what + " (" + std::to_string(n) + " object" + (n == 1 ? "" : "s") + ")";
}

Vec3 centroid(const Layout& layout, const std::vector<std::size_t>& idx) {
  Vec3 c = Vec3::Zero();
  for (std::size_t i : idx) c += layout.placements[i].X_W_to.translation();
  return c / static_cast<double>(idx.size());
}

std::string degrees(double rad) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f°", rad_to_deg(rad));
  return buf;
}

}  // namespace

Expected<Applied> refine(const Layout& layout, const primitives::Move& m, const scene::Scene& scene) {
  auto names = select_objects(layout, m.selection, scene);
  if (!names) return names.error();
  Applied out{layout, ""};
  std::vector<std::string> bases;
  // a lift or a lowering moves only what was said: its base stays on the table
  const bool vertical = m.direction == "up" || m.direction == "down";
  const auto idx = vertical ? ensure_placed(out.layout, *names, scene)
                            : ensure_placed_with_bases(out.layout, *names, scene, bases);
  const std::string frame = m.frame.empty() ? default_frame(out.layout, idx) : m.frame;
  Vec3 d_W;
  std::string how;
  if (!m.direction.empty()) {
    auto v = scene::direction_in_world(scene, frame, m.direction);
    if (!v) return v.error();
    d_W = *v;
    how = m.direction + " relative to " + (frame == scene::kRobotFrame ? "the robot" : frame == scene::kWorldFrame ? "the world" : frame);
  } else {
    const std::string& to = m.toward.empty() ? m.away_from : m.toward;
    const Vec3 goal = to == scene::kRobotFrame ? scene.robot().X_WB.translation()
                                               : scene.find(to)->X_WO.translation();
    Vec3 v = goal - centroid(out.layout, idx);
    v.z() = 0;
    if (v.norm() < 1e-6) {
      return Error(ErrorCode::kInfeasible, "The selection is already at " + to + ", so there is no direction toward it.");
    }
    d_W = v.normalized() * (m.toward.empty() ? -1.0 : 1.0);
    how = (m.toward.empty() ? "away from " : "toward ") + (to == scene::kRobotFrame ? std::string("the robot") : to);
  }
  for (std::size_t i : idx) out.layout.placements[i].X_W_to.translation() += m.magnitude * d_W;
  const std::string what = group_name(m.selection, idx.size() - bases.size(), out.layout, idx);
  if (auto off = past_table_edge(out.layout, idx, m.magnitude * d_W, what, scene)) return *off;
  out.message = "Moved " + what + " " + metres(m.magnitude) + " " + how + carried_words(bases);
  order_moved_in_place(out.layout, layout.placements.size(), m.magnitude * d_W);
  order_carried_first(out.layout, bases, scene);
  return out;
}

namespace {

// After turning an arrangement as a whole: when its footprint now hangs over an edge of the
// surface it stands on but would fit on it, shift it inward that much. The words of the shift,
// or "" when none was needed or it cannot fit.
std::string shift_onto_surface(Layout& layout, const std::vector<std::size_t>& idx, const scene::Scene& scene) {
  const scene::Object* ref = scene.find(default_frame(layout, idx));
  if (!ref) return "";
  const Surface s = top_surface(*ref);
  const Pose X_SW = s.X_WS.inverse();
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (std::size_t i : idx) {
    const Box b = scene.find(layout.placements[i].object)->box_at(layout.placements[i].X_W_to);
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const Vec3 l = X_SW * (b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), 0.0));
        x0 = std::min(x0, l.x()); x1 = std::max(x1, l.x());
        y0 = std::min(y0, l.y()); y1 = std::max(y1, l.y());
      }
    }
  }
  const double hx = s.half_x - kEdgeMargin, hy = s.half_y - kEdgeMargin;
  if (x1 - x0 > 2 * hx || y1 - y0 > 2 * hy) return "";
  auto inward = [](double lo, double hi, double h) { return lo < -h ? -h - lo : hi > h ? h - hi : 0.0; };
  const Vec3 shift_S(inward(x0, x1, hx), inward(y0, y1, hy), 0.0);
  if (shift_S.norm() < 1e-6) return "";
  const Vec3 shift_W = s.X_WS.linear() * shift_S;
  for (std::size_t i : idx) layout.placements[i].X_W_to.translation() += shift_W;
  return ", then moved it " + metres(shift_W.norm()) + " inward so it stays on " + ref->name;
}

}  // namespace

Expected<Applied> refine(const Layout& layout, const primitives::Rotate& r, const scene::Scene& scene) {
  auto names = select_objects(layout, r.selection, scene);
  if (!names) return names.error();
  auto turn = [&](bool group) {
    Applied out{layout, ""};
    const auto idx = ensure_placed(out.layout, *names, scene);
    const Mat3 Rz = rot_z(r.angle);
    const Vec3 c = centroid(out.layout, idx);
    for (std::size_t i : idx) {
      Pose& X = out.layout.placements[i].X_W_to;
      X.linear() = nearest_equivalent(Rz * X.linear(), out.layout.placements[i].X_W_from.linear());
      if (group) {
        Vec3 p = X.translation() - c;
        p = Rz * p;
        X.translation() = c + p;
      }
    }
    out.message = "Turned " + group_name(r.selection, idx.size(), out.layout, idx) + " " +
                  degrees(r.angle) + (group ? " as a whole about its centre" : ", each about its own centre");
    if (group && idx.size() > 1 && !check_layout(out.layout, scene)) out.message += shift_onto_surface(out.layout, idx, scene);
    return out;
  };
  Applied each = turn(r.group_pivot);
  if (r.group_pivot || names->size() == 1) return each;
  // Turning each object in place may make neighbours overlap; then the arrangement turns as
  // a whole, which keeps their spacing.
  if (!check_layout(each.layout, scene)) {
    Applied group = turn(true);
    if (check_layout(group.layout, scene)) {
      group.message += " (turning each one in place would make them overlap)";
      return group;
    }
  }
  return each;
}

Expected<Applied> refine(const Layout& layout, const primitives::Align& a, const scene::Scene& scene) {
  auto names = select_objects(layout, a.selection, scene);
  if (!names) return names.error();
  Applied out{layout, ""};
  std::vector<std::string> bases;
  const auto idx = ensure_placed_with_bases(out.layout, *names, scene, bases);
  const std::string of = a.of.empty() ? default_frame(out.layout, idx) : a.of;
  const scene::Object* ref = scene.find(of);
  if (!ref) return Error(ErrorCode::kNotFound, "There is nothing to align to: say which table.");
  const Surface s = top_surface(*ref);
  const Pose X_SW = s.X_WS.inverse();
  // The selection's footprint in the reference's frame.
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (std::size_t i : idx) {
    const scene::Object* o = scene.find(out.layout.placements[i].object);
    const Box b = o->box_at(out.layout.placements[i].X_W_to);
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        for (int sz : {-1, 1}) {
          const Vec3 corner = b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), sz * b.half().z());
          const Vec3 l = X_SW * corner;
          x0 = std::min(x0, l.x()); x1 = std::max(x1, l.x());
          y0 = std::min(y0, l.y()); y1 = std::max(y1, l.y());
        }
      }
    }
  }
  Vec3 shift_S = Vec3::Zero();
  // Flush with an edge is touching it: the gap is 0 (CONTRACT §2).
  if (a.to == "left_edge") shift_S.x() = -s.half_x - x0;
  if (a.to == "right_edge") shift_S.x() = s.half_x - x1;
  if (a.to == "front_edge") shift_S.y() = -s.half_y - y0;
  if (a.to == "back_edge") shift_S.y() = s.half_y - y1;
  if (a.to == "center") shift_S = Vec3(-(x0 + x1) / 2, -(y0 + y1) / 2, 0);
  if (a.to == "center_x") shift_S.x() = -(x0 + x1) / 2;  // "centred left to right": the depth stays
  if (a.to == "center_y") shift_S.y() = -(y0 + y1) / 2;
  const Vec3 shift_W = s.X_WS.linear() * shift_S;
  for (std::size_t i : idx) out.layout.placements[i].X_W_to.translation() += shift_W;
  const std::string where = a.to == "center"     ? "centred on " + of
                            : a.to == "center_x" ? "centred left to right on " + of
                            : a.to == "center_y" ? "centred front to back on " + of
                                             : "flush with the " + a.to.substr(0, a.to.find('_')) + " edge of " + of;
  out.message = "Moved " + group_name(a.selection, idx.size() - bases.size(), out.layout, idx) + " " + metres(shift_W.norm()) +
                " so it is " + where + carried_words(bases);
  order_moved_in_place(out.layout, layout.placements.size(), shift_W);
  order_carried_first(out.layout, bases, scene);
  return out;
}

}  // namespace mortar::plan::internal
