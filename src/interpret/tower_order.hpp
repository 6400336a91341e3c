#pragma once
// "A tower on table 1: a yellow brick at the bottom, a red one on it, then yellow, then red":
// one tower told by the order of its objects. Its commas and "then"s list the tower's levels,
// they are no steps of their own, so the sentence is read whole.
#include <nlohmann/json.hpp>

#include "analysis.hpp"

namespace mortar::interpret::internal {

bool tells_one_tower_in_order(const Analysis& a);

// True when the program read from the whole sentence uses every object the words name one by
// one ("…, then put the red block on top of it" read whole must not drop the red block).
bool uses_every_named_object(const Analysis& a, const nlohmann::json& program);

}  // namespace mortar::interpret::internal
