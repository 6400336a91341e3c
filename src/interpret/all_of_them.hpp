#pragma once
// "stack em all up, red at bottom", "pile them all, the blue one on top": "them all" said first,
// with nothing said or planned before, means every object of the one kind the scene has.
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The words with "them all" ("em all", "all of them") said as "all the <kind>", or nothing when
// the turn has no such words, something came before them, or the scene has several kinds.
std::optional<std::string> them_all_as_kind(std::string_view text, const SceneIndex& index, const Context& ctx);

}  // namespace mortar::interpret::internal
