#pragma once
// Groups picked by position: "every other brick (on the cart)", "every second block", "alternate
// bricks", "the top layer of the pallet". The phrase becomes an exact count and the objects not
// picked go to `exclude`.
#include <optional>
#include <string_view>
#include <vector>

#include "exception_words.hpp"
#include "exceptions.hpp"

namespace mortar::interpret::internal {

std::optional<Counted> count_picked(std::string_view text, const std::vector<exception_words::Token>& t, const SceneIndex& idx);

}  // namespace mortar::interpret::internal
