#pragma once
// Moving a wall or a row that stands in the scene when none is planned ("move the wall 80 cm
// to the right", "shift the whole row up to the back edge"): its objects are moved together,
// by that much or flush with that edge; the planner orders them so each lands on free ground,
// or says why they cannot go there.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The MOVE or ALIGN of the standing structure's objects, or nothing when the words do not
// move such a structure.
std::optional<Interpretation> move_standing_wall(const Analysis& a);

}  // namespace mortar::interpret::internal
