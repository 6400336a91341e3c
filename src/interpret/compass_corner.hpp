#pragma once
// "in the north-east corner of the deck table": compass words are the world's (CONTRACT §2:
// north = +y, east = +x); the corner they name is found in the target's own frame, through its
// yaw, and becomes that corner's anchor.
#include "task_frame.hpp"

namespace mortar::interpret::internal {

void anchor_compass_corner(const TaskFrame& f, Interpretation& r);

}  // namespace mortar::interpret::internal
