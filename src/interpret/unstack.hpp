#pragma once
// Taking the top object off a planned tower: "take off the top one", "remove the top cube",
// "lift the top one off the tower". It goes down on the table the tower stands on.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> take_off_top(const Analysis& a);

// "take away the rightmost brick", "get rid of the last one on the right": one object out of
// what is planned, which no primitive says yet; a refusal that says what works instead,
// never a guess (a tower's top one goes by take_off_top, a course by the structure's change).
std::optional<Interpretation> remove_one_planned(const Analysis& a);

}  // namespace mortar::interpret::internal
