#pragma once
// CONTINUE: building on a wall, tower or row that already stands in the scene ("one more course
// on the wall", "finish the wall off at four courses", "two more blocks on the tower", "build
// the tower up to five blocks", "put every spare block on the tower"). Its objects stay where
// they are; the planner recognises the pattern and carries it on.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The program (or the question) for words that continue a standing structure, or nothing.
std::optional<Interpretation> continue_standing(const Analysis& a);
// The same, whether or not the schema has CONTINUE yet (for the stage's own tests).
std::optional<Interpretation> read_continue(const Analysis& a);

}  // namespace mortar::interpret::internal
