#pragma once
// Box-on-box contacts for the physics check, in place of MuJoCo 2.2.2's own box-box collider,
// which misleads stacked and turned bricks two ways:
// - its edge-edge clipping reports contacts far deeper than the boxes overlap: a brick set down
//   turned 48.75° on a table got one 0.22 m deep beside its four true corners (for 1-41 µm of
//   real penetration), and the solver threw it off the table (fixed upstream in MuJoCo 3.x);
// - for a brick flush on a brick it reports the depth sometimes as half the boxes' overlap and
//   sometimes as all of it, so the bed sinks twice as far and then kicks the brick up.
// Face on face (the least-overlap axis a face normal, the other box's face within 1.8° of
// opposite) the contacts are computed here: the corners of the two faces' overlap, each with its
// own depth along the normal. Otherwise MuJoCo's collider is used, minus every contact deeper
// along its normal than the boxes' projections on that normal overlap (no real contact is).
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

namespace mortar::sim::internal {

// The overlap [m] of two boxes' projections on the unit normal n (negative when they are apart).
// Boxes as centres, rotation matrices (row-major, MuJoCo's geom_xmat) and half-sizes.
double overlap_along(const mjtNum* n, const mjtNum* p1, const mjtNum* R1, const mjtNum* h1, const mjtNum* p2,
                     const mjtNum* R2, const mjtNum* h2);

// Routes MuJoCo's box-box pairs through the guard (once per process; idempotent, thread-safe).
void guard_box_contacts();

}  // namespace mortar::sim::internal
