#pragma once
// A clause that only says where the arrangement of the clause before stands against an edge
// ("…, flush with the front edge, …", "…, hard against the left edge"): no verb and no objects
// of its own, so it qualifies that clause (CONTRACT §2 "flush with", "up against") rather than
// being a move of everything afterwards.
#include "analysis.hpp"

namespace mortar::interpret::internal {

bool only_qualifies_an_edge(const Analysis& a);

}  // namespace mortar::interpret::internal
