#pragma once
// Lists of names as a sentence says them ("a, b and c"), for every message that names several things.
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace mortar {

// "", "a", "a and b", "a, b and c". With more than `max_shown` items the first `max_shown` are named
// and the rest counted: "a, b and 3 more".
std::string and_list(const std::vector<std::string>& items,
                     std::size_t max_shown = std::numeric_limits<std::size_t>::max());

}  // namespace mortar
