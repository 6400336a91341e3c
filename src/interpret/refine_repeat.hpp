#pragma once
// Saying the last shift again: "again", "a bit more", "same again", "do that once more",
// "twice as far", "half as far again".
#include "analysis.hpp"

namespace mortar::interpret::internal {

// The words ask for the last shift (or turn) once more.
bool repeats_last_change(const Analysis& a);

// How many times the last shift's distance: 2 for "twice as far" / "double that", 0.5 for
// "half as far", 1 otherwise.
double repeat_factor(const Analysis& a);

}  // namespace mortar::interpret::internal
