#pragma once
// A label every object of one kind shares ("half block" on all six half blocks) names that
// kind: "three half blocks", "a half-block tower" count and choose them as a kind, not as a
// group of named objects taken whole.
#include <string>
#include <vector>

#include "references.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

// True when `names` (the objects a label phrase matched) are two or more, all of one movable
// kind, and all the objects of that kind.
bool label_is_kind(const SceneIndex& index, const std::vector<std::string>& names);

// `m` made a mention of kind `type` with its objects `names`, plural as the noun is said (or before
// a structure word: "a half-block tower").
void as_kind(Mention& m, const std::vector<Word>& w, const std::string& type, std::vector<std::string> names);

}  // namespace mortar::interpret::internal
