#pragma once
// "… two courses of two, to the right of the one that's there", "a 2 by 2 grid on the course
// table, to the right of the wall": a new layout placed by a structure that stands on its
// target, on the side named in the target's frame (PRIMITIVES `beside`).
#include "task_frame.hpp"

namespace mortar::interpret::internal {

// Adds `beside` to the program's layout when the words place it by a standing structure.
void place_by_standing(const TaskFrame& f, Interpretation& r);

}  // namespace mortar::interpret::internal
