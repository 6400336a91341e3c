#pragma once
// Colour groups that choose objects: "the warm-coloured cubes" (red, orange, yellow and their
// like), "the cool colours" (blue, green, purple and their like), "the primary colours" (red,
// blue, yellow), "the secondary ones" (orange, green, purple).
#include <string>
#include <string_view>
#include <vector>

namespace mortar::interpret::internal {

// The basic colours a group word names ("warm", "cool", "cold", "pastel"…), or empty.
const std::vector<std::string>& colour_group(std::string_view raw);

// True when an object of colour `colour` (as the scene says it) belongs to `group`.
bool in_colour_group(const std::vector<std::string>& group, std::string_view colour);

// How light a basic colour looks, 0 (black) to 100 (white), or -1 for a colour it does not know:
// "the darkest block", "the palest one" pick by it.
int lightness(std::string_view colour);
// +1 for "darkest" / "darker", -1 for "palest" / "lightest-coloured", else 0.
int shade_word(std::string_view raw);

}  // namespace mortar::interpret::internal
