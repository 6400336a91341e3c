#pragma once
// Replays a planned trajectory with the gripper's jaws at the opening they have at each moment,
// as docs/ROBOTS.md states the model (independently of the planner's bookkeeping): closed on the
// object from the grasp to the release; open by the gripper's clearance beyond the object
// otherwise, from a release to the next grasp as wide as the wider of the two objects needs.
// Two checks: the jaws' boxes against every other object's box (no collision library), and the
// whole cell (arm, load, jaws at that opening) through a CollisionWorld.
#include <algorithm>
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

// The jaws' openings at a segment: one, or the two ends of a dwell where they move.
inline std::vector<double> openings_at(const Planned& p, const scene::Scene& s, const Segment& seg,
                                       const robot::GripperDescription& g) {
  const std::size_t n = p.layout.placements.size();
  const auto open = [&](std::size_t i) { return g.opening(across_jaws(p, s, i), false); };
  const auto closed = [&](std::size_t i) { return g.opening(across_jaws(p, s, i), true); };
  const auto unloaded_after = [&](std::size_t i) { return i + 1 < n ? std::max(open(i), open(i + 1)) : open(i); };
  if (seg.placement < 0) return {open(n - 1)};  // home, after the last release
  const auto i = static_cast<std::size_t>(seg.placement);
  switch (seg.kind) {
    case SegmentKind::kApproach:
    case SegmentKind::kDescend: return {i == 0 ? open(0) : unloaded_after(i - 1)};
    case SegmentKind::kGrasp: return {i == 0 ? open(0) : unloaded_after(i - 1), closed(i)};
    case SegmentKind::kLift:
    case SegmentKind::kTransfer:
    case SegmentKind::kPlace: return {closed(i)};
    case SegmentKind::kRelease: return {closed(i), unloaded_after(i)};
    case SegmentKind::kRetreat:
    case SegmentKind::kHome: return {unloaded_after(i)};
  }
  return {};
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
  for (const Segment& seg : p.trajectory.segments) {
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
    for (double opening : openings_at(p, s, seg, geometry.gripper())) {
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
