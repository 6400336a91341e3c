#pragma once
// A standing wall or tower the sentence does not mention is no supply: "build a wall four
// high on Table 1, any bricks will do" takes bricks from the supplies, never out of the wall
// that stands on Table 2. Its objects go into the task's exclude, so the planner leaves them.
#include "task_frame.hpp"

namespace mortar::interpret::internal {

// Adds the members of every standing wall or tower (two courses or more, on a work surface)
// that no mention names to the exclude of each task in `r` that names no source or objects.
void keep_standing(const TaskFrame& f, Interpretation& r);

}  // namespace mortar::interpret::internal
