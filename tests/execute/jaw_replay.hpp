#pragma once
// Replays a planned trajectory with the gripper's jaws at the opening they have at each moment,
// as docs/ROBOTS.md states the model: closed on the object from the grasp to the release; open
// by the gripper's clearance beyond the object otherwise (after a release, possibly already as
// wide as the next object needs). Each segment's recorded opening must be the model's; a dwell
// is tested at every opening its jaws pass (1 mm apart). Two checks: the jaws' boxes against
// every other object's box (no collision library), and the whole cell (arm, load, jaws at that
// opening) through a CollisionWorld.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "exec_fixture.hpp"

namespace mortar::execute::testing {

// Placement i's object's width across the jaws' closing axis (the TCP's x at the grasp) [m].
inline double across_jaws(const Planned& p, const scene::Scene& s, std::size_t i) {
  const plan::Placement& pl = p.layout.placements[i];
  const Mat3 R_grasp = p.motions[i * plan::kStepsPerCycle + static_cast<std::size_t>(plan::Step::kDescend)].X_W_tcp.linear();
  const Vec3 a = pl.X_W_from.linear().transpose() * R_grasp.col(0);
  return a.cwiseAbs().dot(s.find(pl.object)->size);
}

// Whether the opening a segment records is the one the model gives it, or else what is wrong.
inline std::string model_mismatch(const Planned& p, const scene::Scene& s, const Segment& seg,
                                  const robot::GripperDescription& g) {
  const std::size_t n = p.layout.placements.size();
  const auto open = [&](std::size_t i) { return g.opening(across_jaws(p, s, i), false); };
  const auto closed = [&](std::size_t i) { return g.opening(across_jaws(p, s, i), true); };
  // After release i: open by the clearance, or already as wide as the next pick needs.
  const auto released = [&](std::size_t i, double x) {
    return x == open(i) || (i + 1 < n && open(i + 1) > open(i) && x == open(i + 1));
  };
  const double x = seg.jaw_opening;
  bool ok = false;
  if (seg.placement < 0) {
    ok = released(n - 1, x);  // home, after the last release
  } else {
    const auto i = static_cast<std::size_t>(seg.placement);
    switch (seg.kind) {
      case SegmentKind::kApproach:
      case SegmentKind::kDescend: ok = x == open(i); break;
      case SegmentKind::kGrasp:
      case SegmentKind::kLift:
      case SegmentKind::kTransfer:
      case SegmentKind::kPlace: ok = x == closed(i); break;
      case SegmentKind::kRelease:
      case SegmentKind::kRetreat: ok = released(i, x); break;
      case SegmentKind::kHome: ok = released(i, x); break;
    }
  }
  if (ok) return "";
  return to_string(seg.kind) + " of " + seg.object + " has the jaws open " + std::to_string(x) +
         " m, which the gripper model does not give it";
}

// The openings to test the jaws at through a segment: its own, and for a dwell (where the jaws
// move) every opening between the one before and its own, 1 mm apart.
inline std::vector<double> openings_at(const Segment& seg, double before) {
  if (seg.path.size() > 1 || seg.jaw_opening == before) return {seg.jaw_opening};
  const int n = static_cast<int>(std::ceil(std::abs(seg.jaw_opening - before) / 0.001));
  std::vector<double> out;
  for (int k = 0; k <= n; ++k) out.push_back(before + (seg.jaw_opening - before) * k / n);
  return out;
}

// Objects a box rests on, among `boxes` (the floor as −1).
inline std::vector<int> supports_among(const Box& b, const std::vector<Box>& boxes, int self) {
  std::vector<int> out;
  for (std::size_t j = 0; j < boxes.size(); ++j) {
    if (static_cast<int>(j) != self && std::abs(boxes[j].top_z() - b.bottom_z()) < 0.004 &&
        footprints_overlap(b, boxes[j])) {
      out.push_back(static_cast<int>(j));
    }
  }
  out.push_back(-1);
  return out;
}

// The first moment, every dt, where a jaw at its opening cuts into an object other than the one
// it handles, or the cell check fails; "" when none does. Both at the planner's own tolerance
// (objects shrunk 1 mm: touching is not a contact); at half of it, 2 of 100 seeded tabletop cells
// show a jaw 0.5-1 mm into a taller neighbour, which the planner counts as touching.
inline std::string first_jaw_or_cell_hit(const Planned& p, const scene::Scene& s, double dt) {
  const auto geometry = make_geometry(s);
  const robot::Arm arm = plan::make_arm(s);
  CollisionWorld world(s, geometry, 0.001);
  std::vector<Box> boxes;
  for (const auto& o : s.objects()) boxes.push_back(o.box());
  // The program starts with the jaws open for the first pick.
  double before = p.layout.placements.empty() ? 0.0 : geometry.gripper().opening(across_jaws(p, s, 0), false);
  for (const Segment& seg : p.trajectory.segments) {
    if (auto wrong = model_mismatch(p, s, seg, geometry.gripper()); !wrong.empty()) return wrong;
    // Approaching a pick (the dwell that opens the jaws for it, too), the gripper handles nothing.
    Allowed allowed;
    int handled = -1;
    if (seg.placement >= 0) {
      const plan::Placement& pl = p.layout.placements[static_cast<std::size_t>(seg.placement)];
      const int oi = s.index_of(pl.object);
      const scene::Object& o = s.objects()[static_cast<std::size_t>(oi)];
      if (seg.kind == SegmentKind::kGrasp) {
        world.attach(oi, arm.tcp_pose(seg.path.front()).inverse(Eigen::Isometry) * pl.X_W_from);
      }
      if (seg.kind == SegmentKind::kRelease && world.carried() == oi) {
        world.detach(pl.X_W_to);
        boxes[static_cast<std::size_t>(oi)] = o.box_at(pl.X_W_to);
      }
      if (seg.kind != SegmentKind::kApproach && seg.kind != SegmentKind::kTransfer) {
        allowed.gripper = {oi};
        handled = oi;
      }
      if (seg.kind == SegmentKind::kLift || seg.kind == SegmentKind::kGrasp) {
        allowed.carried = supports_among(o.box_at(pl.X_W_from), boxes, oi);
      }
      if (seg.kind == SegmentKind::kPlace) allowed.carried = supports_among(o.box_at(pl.X_W_to), boxes, oi);
    }
    const std::vector<double> openings = openings_at(seg, before);
    before = seg.jaw_opening;
    for (double opening : openings) {
      world.set_jaw_opening(opening);
      for (double t = seg.start;; t += dt) {
        const double tc = std::min(t, seg.start + seg.duration);
        const robot::Joints q = p.trajectory.at(tc);
        const std::string when = to_string(seg.kind) + " of " + seg.object + " at " + std::to_string(tc) + " s";
        const Pose X_WF = s.robot().X_WB * geometry.frames(q)[robot::kFlangeFrame];
        for (const Box& jaw : geometry.jaw_boxes(X_WF, opening)) {
          for (std::size_t k = 0; k < boxes.size(); ++k) {
            if (static_cast<int>(k) == handled || static_cast<int>(k) == world.carried()) continue;
            if (boxes_overlap(jaw, boxes[k], 0.0005)) {
              return when + ": a jaw open " + std::to_string(opening) + " m cuts into " + s.objects()[k].name;
            }
          }
        }
        if (auto c = world.check(q, allowed)) return when + ": " + c->part + " hits " + c->obstacle;
        if (t >= seg.start + seg.duration) break;
      }
    }
  }
  return "";
}

}  // namespace mortar::execute::testing
