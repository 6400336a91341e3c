#pragma once
// Edge offsets (CONTRACT §2): "150 mm in from the left edge" = x {left, 0.15}; "flush with",
// "up against", "hard against", "at" or "along" the back edge = y {back, 0}; "centred left to
// right" = x {center}. Measured from that edge of the target to the layout's footprint.
#include <optional>
#include <vector>

#include "analysis.hpp"

namespace mortar::interpret::internal {

struct PositionHit {
  nlohmann::json position = nlohmann::json::object();  // {x?: {edge, offset_m?}, y?: …}
  std::vector<std::size_t> length_words;              // the words of the lengths it used
};

std::optional<PositionHit> read_position(const Analysis& a, const std::vector<Length>& lengths);

}  // namespace mortar::interpret::internal
