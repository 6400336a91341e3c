#pragma once
// Sentences that point at what already stands by describing it, said again in plain terms
// before they are read:
//   "Table 2 is the one with the wall on it; build a 2x2 on the other one" -> "… on Table_1"
//   "the table without the wall"                                         -> "Table_1"
//   "a second wall on table 1, same as the one on table 2"               -> "a wall of 2 courses of 4 …"
//   "take two bricks off the top of the wall and put them on table 1"    -> "put brick_8 and brick_7 on …"
#include <optional>
#include <string>
#include <string_view>

#include "references.hpp"

namespace mortar::interpret::internal {

// The sentence said with names and sizes in place of the descriptions, or nothing.
std::optional<std::string> standing_reference(std::string_view text, const SceneIndex& index);

}  // namespace mortar::interpret::internal
