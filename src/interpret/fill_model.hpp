#pragma once
// "Build the wall from the model on Table 2": the scene's building model (its target
// structure) as BUILD_MODEL, with the user's overrides in words — "only the first two courses",
// "but 10 cm further back" — in the same sentence or as a follow-up to the model just planned.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The program (or question, or refusal) when the words ask for the building model or change the
// one just planned; nullopt otherwise.
std::optional<Interpretation> build_from_model(const Analysis& a);

}  // namespace mortar::interpret::internal
