#pragma once
// "Red bricks, four of them, …", "the yellow ones - just three of those": a count said after the
// group it takes from, as an apposition; the group is where they come from, the number how many.
#include "analysis.hpp"

namespace mortar::interpret::internal {

// The count of "N of them/those/these" after the words [from, …), or 0.
int count_of_them(const Analysis& a, std::size_t from);

}  // namespace mortar::interpret::internal
