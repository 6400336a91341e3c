#pragma once
// Curves and steps (issue 14): sentences that ask for an ARC (a curved row or wall, a ring) or
// a STEPPED structure (a pyramid, stairs, a racked-back wall end), read whole.
#include <optional>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// "ARC" or "STEPPED" when the words name such a shape, else "".
std::string curve_or_step_op(const Analysis& a);
// "ARC" or "STEPPED" when word i names such a planned structure ("the ring", "that pyramid",
// "the curved wall"), else "".
std::string shape_task(const Analysis& a, std::size_t i);
// The program (or question) for a sentence that builds one, or nothing when it builds none.
std::optional<Interpretation> curves_and_steps(const Analysis& a);

}  // namespace mortar::interpret::internal
