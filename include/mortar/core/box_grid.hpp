#pragma once
// A uniform grid over the world-aligned bounds of many boxes, so that "which boxes may touch
// this one" costs the boxes nearby instead of all of them: checking a scene of 100,000 objects
// stays near linear. Boxes far larger than a cell (a floor slab) are kept aside and are near
// every box. Coordinates of any size are safe (cells are clamped, never overflow).
#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mortar/core/box.hpp"

namespace mortar {

class BoxGrid {
 public:
  // `pad` [m] grows every box's bounds, so boxes that only touch share a cell.
  explicit BoxGrid(const std::vector<Box>& boxes, double pad = 0.01);

  // Indices of the boxes whose padded bounds may meet box `i`'s, `i` itself excluded, ascending.
  std::vector<std::size_t> near(std::size_t i) const;

 private:
  struct Span {
    std::int64_t lo[3], hi[3];
  };
  Span span_of(const Box& b) const;

  double cell_ = 0.25;  // [m]
  double pad_;
  std::vector<Span> spans_;
  std::vector<bool> large_flag_;
  std::vector<std::size_t> large_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells_;
};

}  // namespace mortar
