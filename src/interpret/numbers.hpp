#pragma once
// Numbers and units: number words ("twenty-five", "a dozen", "half a dozen", "a couple"),
// ordinals ("second", "3rd"), lengths with units (mm … ft, "half a metre") and angles.
#include <optional>
#include <string_view>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

// Value of a single number word ("seven" -> 7, "twenty" -> 20), or none.
std::optional<double> number_word(std::string_view w);
// Position of an ordinal ("first" -> 1, "2nd" -> 2, "third" -> 3), or none.
std::optional<int> ordinal_word(std::string_view w);

// Merges digits and number-word sequences in `words` into single numeric words (is_num).
// "twenty five" -> 25, "a dozen" -> 12, "half a dozen" -> 6, "a couple of" -> 2,
// "one and a half" -> 1.5, "- 90" -> -90.
void merge_numbers(std::vector<Word>& words);

// Metres per canonical unit word ("mm", "cm", "m", "inch", "foot"), or none.
std::optional<double> unit_metres(std::string_view w);

// A length found in the words: value [m] and the span [begin, end) it covers.
struct Length {
  double metres = 0.0;
  std::size_t begin = 0, end = 0;
};
// Every "number unit" (and "a/half a unit") in the words, in order.
std::vector<Length> find_lengths(const std::vector<Word>& words);

// A bare number not followed by a unit or a counted noun is reported by the callers.

// True when the number that ends a would-be name ("wall 4" in "a wall four high", "bricks 5"
// in "bricks 5 high") is a size of the thing instead: a dimension word follows at `after`
// (high, long, courses, by N, …) and the noun at `noun` is plural or follows "a"/"an".
bool count_not_name(const std::vector<Word>& words, std::size_t noun, std::size_t after);

// Angle in degrees found in the words ("90 degrees", "quarter turn", "45°"), with its span.
struct Angle {
  double deg = 0.0;
  std::size_t begin = 0, end = 0;
  bool explicit_unit = false;
};
std::optional<Angle> find_angle(const std::vector<Word>& words);

}  // namespace mortar::interpret::internal
