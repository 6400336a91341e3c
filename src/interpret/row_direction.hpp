#pragma once
// Which way a row runs by an edge it is said against: "along the back edge", "against the left
// side", "down the right-hand side", "parallel to its left edge", "perpendicular to the front
// edge" (CONTRACT §2: a row along an edge runs parallel to it).
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

struct EdgeRelation {
  std::string along;       // "left_right" or "front_back": the way the row runs on the table
  bool relation = false;   // "parallel to" / "perpendicular to" an edge: a direction, not a way each piece lies
};

// The direction an edge phrase gives the row, or an empty `along` when no edge phrase says it.
EdgeRelation edge_relation_direction(const Analysis& a);

}  // namespace mortar::interpret::internal
