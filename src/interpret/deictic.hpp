#pragma once
// Words that point ("there", "here", "it", "that one") with nothing to point at get a question,
// not a guess: "put it there" with nothing planned and no place named asks where and what.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> unresolved_pointing(const Analysis& a);

}  // namespace mortar::interpret::internal
