#pragma once
// Scene names that are also grammar words (issue 9 point 4): brick "1" and the pronoun "one"
// (block "A" and the article "a" are article_a.hpp's).
#include <cstddef>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

// "the blocks one on top of the other": "one" at `j` is a pronoun, not block 1.
bool one_as_pronoun(const std::vector<Word>& w, std::size_t j);

}  // namespace mortar::interpret::internal
