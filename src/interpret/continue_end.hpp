#pragma once
// The end of a standing row or wall the words grow: "one more on the right", "add one on the
// left end", "a paver at each end", "both ends". Read for CONTINUE's `end`.
#include <cstddef>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// "left", "right", "front", "back", "both", or "" when the words [b, e) name no end.
std::string continue_end_said(const Analysis& a, std::size_t b, std::size_t e);

}  // namespace mortar::interpret::internal
