#pragma once
// Words as messages and readers use them: lists of names as a sentence says them ("a, b and c"),
// and names compared without case.
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace mortar {

// "", "a", "a and b", "a, b and c". With more than `max_shown` items the first `max_shown` are named
// and the rest counted: "a, b and 3 more".
std::string and_list(const std::vector<std::string>& items,
                     std::size_t max_shown = std::numeric_limits<std::size_t>::max());

// The text in lower case (ASCII letters only; names and type words of scenes, headers).
std::string lower_case(std::string_view s);

}  // namespace mortar
