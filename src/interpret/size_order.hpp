#pragma once
// "largest at the bottom", "by size, biggest first", "smallest on top": a tower's objects ordered
// by their size, bottom first.
#include <string>
#include <vector>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// +1: the largest at the bottom; -1: the smallest at the bottom; 0: the words say no size order.
int size_order(const Analysis& a);

// `names` (bottom first) sorted by volume in the direction `dir` gives; equal sizes keep their order.
void sort_by_size(const Analysis& a, std::vector<std::string>& names, int dir);

}  // namespace mortar::interpret::internal
