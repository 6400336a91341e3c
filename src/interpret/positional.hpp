#pragma once
// Positional words that pick objects out of a group: "the leftmost brick", "the two closest
// blocks", "the one in the middle", measured where each object stands.
#include <string>
#include <vector>

#include "mortar/scene/scene.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

// The positional key a word names: "leftmost", "the left brick", "the closest", or "".
std::string positional_key(const Word& p, bool adjective_ok);

// Value to minimise for a positional key: left/right/front/back in the support's frame, top/
// bottom by height, closest/farthest by horizontal distance from the robot base.
double positional_value(const scene::Scene& scene, const std::string& name, const std::string& key);

// The objects of `names` at the extreme of every key in turn (ties within 1 cm kept), or the
// `count` most extreme by the first key when a count is given ("the two leftmost bricks").
std::vector<std::string> pick_extreme(const scene::Scene& scene, std::vector<std::string> names,
                                      const std::vector<std::string>& keys, int count);

// "(the blocks on the left half) of the sorting table": the words after "half" that name what
// the objects stand on, so the mention takes them in; returns the index past them.
std::size_t past_support_words(const scene::Scene& scene, const std::vector<Word>& w, std::size_t k,
                               const std::string& name);

}  // namespace mortar::interpret::internal
