#pragma once
// "Move the line 3 cm back from the edge", "pull it away from the left edge": the way away from
// an edge (CONTRACT §2: front edge −y, so away from it is forward). The edge is the one named,
// else the one the last task was laid at.
#include <optional>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The direction word (left, right, forward, backward) when the word at `i` ("back", "away")
// starts "… from the [side] edge"; nothing otherwise.
std::optional<std::string> away_from_edge(const Analysis& a, std::size_t i);

}  // namespace mortar::interpret::internal
