#pragma once
// Words that point at nothing must ask (issue 9): "put this one on top of that pile", "put it on
// the other one", "put the block on the top shelf" among several blocks, said when nothing was
// said, built or planned before: which object is meant cannot be told, so the turn asks.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The question when what the turn moves is a word that points ("this one", "it" with only "the
// other one" besides) or "the <kind>" with several of that kind, and nothing came before; else
// nothing. `before` says whether anything was said or planned before this turn.
std::optional<Interpretation> vague_mover(const Analysis& a, bool before);

}  // namespace mortar::interpret::internal
