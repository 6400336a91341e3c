#pragma once
// Blocks named A, B, C…: "a" is also the article. "Put A on B" names block A; "in a line",
// "a red block" do not.
#include <cstddef>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

// True when the word at `i` is "a" used as the article: a noun phrase follows it ("a line",
// "a red block"), not a preposition, a conjunction, a number, another one-letter name or the end.
bool reads_as_article(const std::vector<Word>& w, std::size_t i);

}  // namespace mortar::interpret::internal
