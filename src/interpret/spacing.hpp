#pragma once
// Spacing words (CONTRACT §2): "N apart", "with N gaps", "N between them" are the clear gap
// between neighbouring faces; "on N centres", "N on centre", "N centre to centre", "at N
// pitch" the distance between centres; "touching", "no gaps" a gap of zero. A bare number
// with such a word ("400 on centre", "300 apart") is millimetres when it is 20 or more.
#include <optional>
#include <vector>

#include "analysis.hpp"

namespace mortar::interpret::internal {

struct SpacingHit {
  enum class Kind { kPitch, kGap, kTouching };
  Kind kind = Kind::kGap;
  double metres = 0.0;
  std::size_t begin = 0, end = 0;
};

// True for the words that make a length a spacing.
bool is_pitch_word(const Analysis& a, std::size_t k);
bool is_gap_word(const Analysis& a, std::size_t k);

// "with 150 mm gaps", "150 gaps", "gap 10 cm": a gap given a size, which only a row of
// objects has (a lone "gap" is a place: "in the gap").
bool gap_with_a_size(const Analysis& a);

// "butt-jointed", "butted up", "with no gaps": objects laid touching, which only a row has.
bool says_butt_jointed(const Analysis& a);

// The spacing the words give, or nothing.
std::optional<SpacingHit> read_spacing(const Analysis& a, const std::vector<Length>& lengths);

}  // namespace mortar::interpret::internal
