#pragma once
// "the other way round", "reverse it", "flip the order" after an ordered stack or row: the same
// objects again, in the reverse order (the last turn is taken back and laid again reversed).
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> reverse_last_order(const Analysis& a);

}  // namespace mortar::interpret::internal
