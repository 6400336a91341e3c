#pragma once
// Size words that choose objects: "the small ones", "the two big blocks", "the larger cubes".
// Sizes are relative to the other candidates: the volumes split into a smaller and a larger
// group at their widest gap, "small" takes the smaller group, "big" the larger one.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mortar/scene/scene.hpp"

namespace mortar::interpret::internal {

enum class SizeWord { kSmall, kBig, kSmallest, kBiggest };

// The size a word names ("little", "tiny", "large", "biggest", …), or nothing.
std::optional<SizeWord> size_word(std::string_view raw);

// Of `names` (in scene order), the ones a size word picks. The smaller / larger group for
// small / big (all of them when they are all one size); the extreme one (or `count` extreme
// ones) for a superlative.
std::vector<std::string> pick_by_size(const scene::Scene& scene, const std::vector<std::string>& names,
                                      SizeWord size, int count);

}  // namespace mortar::interpret::internal
