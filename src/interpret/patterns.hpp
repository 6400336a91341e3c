#pragma once
// Requests the planner has no primitive for yet, answered with a plain refusal that says what
// would work instead, rather than a plan that silently drops part of what was asked:
// two colours laid in a pattern ("alternating red and grey", "a red/grey checkerboard",
// "courses alternating red and grey") and two objects swapping places.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> two_colour_pattern(const Analysis& a);
std::optional<Interpretation> swap_places(const Analysis& a);

}  // namespace mortar::interpret::internal
