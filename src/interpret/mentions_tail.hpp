#pragma once
// Objects named by the last word of their name: "the deck" is Layout_Deck, "the trolley"
// Stone_Trolley, when that word is no kind of object in the scene and ends no other name.
#include <vector>

#include "lexicon.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

// Adds the mentions to `out`, keeping it in word order.
void add_name_tail_mentions(const Sentence& s, const SceneIndex& index, std::vector<Mention>& out);

}  // namespace mortar::interpret::internal
