#pragma once
// Objects named by an attribute alone: "put yellow on green", "black on the bottom", "the
// blue one on the red". A colour (or material, or label) word with no noun after it names the
// movable objects that have it, when nothing else in the sentence claims the word.
#include <vector>

#include "lexicon.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

// Adds the mentions to `out`, keeping it in word order.
void add_bare_attribute_mentions(const Sentence& s, const SceneIndex& index, std::vector<Mention>& out);

}  // namespace mortar::interpret::internal
