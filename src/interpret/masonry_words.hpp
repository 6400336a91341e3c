#pragma once
// A mason's words in a wall sentence: the bond ("English bond", "Flemish", "stretcher bond",
// "half bricks at the ends"), an L-shaped wall's return leg ("4 along and 3 in the return"),
// and an opening ("leave a 0.9 m gap in the middle for a door"). The lengths it reads as the
// opening's are taken out of the frame's lengths, so they are no joint, height or length.
#include <optional>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

// True when the sentence asks for a mason's bond, a corner or an opening: the pieces come from
// whichever supplies hold them.
bool says_masonry(const Analysis& a);

// Fills f.p's bond, corner and opening; returns the question when a part is missing.
std::optional<Interpretation> read_masonry(TaskFrame& f);

}  // namespace mortar::interpret::internal
