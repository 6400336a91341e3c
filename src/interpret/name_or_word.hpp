#pragma once
// Scene names that are also grammar words (issue 9 point 4): block "A" and the article "a", brick
// "1" and the pronoun "one".
#include <cstddef>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

// "the blocks one on top of the other": "one" at `j` is a pronoun, not block 1.
bool one_as_pronoun(const std::vector<Word>& w, std::size_t j);

// "make a tower with B at the bottom" where a block is named A: "a" at `i` is the article, as it
// is before any word but those that may follow a name ("A on B", "A, C and D", "put A at the
// left", "… on A.").
bool article_not_name(const std::vector<Word>& w, std::size_t i);

}  // namespace mortar::interpret::internal
