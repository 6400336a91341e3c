#pragma once
// "… two courses of two, to the right of the one that's there", "a 2 by 2 grid on the course
// table, to the right of the wall": a new layout placed by a structure that stands on its
// target, on the side named in the target's frame (PRIMITIVES `beside`).
#include "task_frame.hpp"

namespace mortar::interpret::internal {

// Adds `beside` to the program's layout when the words place it by a standing structure, or by
// the objects named after a side phrase ("a row of the small blocks in front of the big ones").
void place_by_standing(const TaskFrame& f, Interpretation& r);

// True when a row or a grid of several objects is laid on a side (left, right, in front, behind)
// of other objects standing on the surface: the pattern goes there, it is no PLACE beside one.
bool lays_beside(const TaskFrame& f);

}  // namespace mortar::interpret::internal
