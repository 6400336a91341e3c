#pragma once
// "put the green blocks on the two tiles, one on each", "a cube on each of the boxes, one per
// box": as many objects as supports, each object on its own support.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// One PLACE on top of each support, or nothing when the words do not pair objects with
// supports one to one (a count that differs is left to the usual reading, which says so).
std::optional<Interpretation> one_on_each(const Analysis& a);

}  // namespace mortar::interpret::internal
