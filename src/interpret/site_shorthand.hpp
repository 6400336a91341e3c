#pragma once
// Site shorthand said the way it is written on a docket (issue 9: voices): "beams x3" (three
// beams), "col +2 blks" (two more blocks on the column), "150 gaps" (150 mm gaps: a bare spacing
// on site is millimetres), "gap 10 cm" (a gap of 10 cm), "butt-jointed" (end to end, touching).
#include <string>
#include <string_view>

namespace mortar::interpret::internal {

// The words with the shorthand spelled out; the text unchanged when it has none. Needs no scene.
std::string without_shorthand(std::string_view text);

}  // namespace mortar::interpret::internal
