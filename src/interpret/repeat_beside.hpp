#pragma once
// "and another", "now one more, 30 cm behind it", "build the same to its right, but in red",
// "do the same with the reds, 10 cm behind": the last planned structure once more on the same
// surface, placed beside it (or wherever it fits), in the colour said if one was.
#include <optional>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> repeat_beside_last(const Analysis& a);

// "now put one on top of that", "another course on top in yellow": one more course on the last
// planned wall, one more object on the last planned stack.
std::optional<Interpretation> on_top_of_last(const Analysis& a);

// A colour of the scene's objects said in the turn ("in red", "with the reds"), or "".
std::string colour_said(const Analysis& a);

}  // namespace mortar::interpret::internal
