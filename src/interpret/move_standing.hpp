#pragma once
// Moving a wall that stands in the scene when none is planned ("move the wall 80 cm to the
// right"): its objects are moved, each by that much; the planner orders them so each lands
// on free ground, or says why they cannot go there.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The MOVE of the standing wall's objects, or nothing when the words do not move such a wall.
std::optional<Interpretation> move_standing_wall(const Analysis& a);

}  // namespace mortar::interpret::internal
