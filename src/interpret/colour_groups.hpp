#pragma once
// Colour groups that choose objects: "the warm-coloured cubes" (red, orange, yellow and their
// like), "the cool colours" (blue, green, purple and their like).
#include <string>
#include <string_view>
#include <vector>

namespace mortar::interpret::internal {

// The basic colours a group word names ("warm", "cool", "cold", "pastel"…), or empty.
const std::vector<std::string>& colour_group(std::string_view raw);

// True when an object of colour `colour` (as the scene says it) belongs to `group`.
bool in_colour_group(const std::vector<std::string>& group, std::string_view colour);

}  // namespace mortar::interpret::internal
