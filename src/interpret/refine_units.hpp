#pragma once
// Distances said in measures of the body or of things not in the scene ("a hand's width", "a
// finger", "an arm's length", "a pencil's length"): no fixed length, so the turn asks for one.
#include <optional>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The measure as said ("a hand's width"), when the words use one.
std::optional<std::string> vague_measure(const Analysis& a);

}  // namespace mortar::interpret::internal
