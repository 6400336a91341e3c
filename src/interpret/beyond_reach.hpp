#pragma once
// A place said by its distance from the robot ("on the floor 2.5 m behind the robot", "three
// metres in front of you") that lies beyond the arm's reach: the task cannot be carried out,
// so it is refused in those words before any question about which table is asked.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The refusal (infeasible), or nothing when no such place is said or it is within reach.
std::optional<Interpretation> beyond_reach(const Analysis& a);

}  // namespace mortar::interpret::internal
