#pragma once
// "the blocks whose colours start with the letter b": objects chosen by a property of their
// colour's name, said as the colours that have it ("the blue, black and brown blocks").
#include <optional>
#include <string>
#include <string_view>

#include "references.hpp"

namespace mortar::interpret::internal {

// The text with "<noun> whose colo(u)r(s) start(s)/begin(s) with (the letter) X" said as the
// colours of the scene's objects of that kind that start with X; "" as the colour list when none
// does (the caller refuses then); nothing when the words say no such thing.
struct ColourInitial {
  std::string text;       // the words read again
  std::string none_with;  // "b" when no colour of the kind starts with it
  std::string noun;       // "blocks"
};
std::optional<ColourInitial> colours_by_initial(std::string_view text, const SceneIndex& idx);

}  // namespace mortar::interpret::internal
