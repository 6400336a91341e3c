#pragma once
// Taking the top object off a planned tower: "take off the top one", "remove the top cube",
// "lift the top one off the tower". It goes down on the table the tower stands on.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> take_off_top(const Analysis& a);

}  // namespace mortar::interpret::internal
