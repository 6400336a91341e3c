#pragma once
// Private: a coarse, conservative map of a cell's free space. A grid of cubes, each holding a
// lower bound on the distance from any point of it to any obstacle box (up to a cap), so that
// a solid's clearance in the open is one pass over the few cubes its box covers instead of a
// query of the obstacle tree. Built lazily, block by block, where the arm goes; an obstacle that
// appears updates the built blocks near it; one that leaves is kept (the bound only gets less
// tight, never wrong).
#include <functional>
#include <memory>
#include <vector>

#include "mortar/core/pose.hpp"

namespace mortar::execute::internal {

// A box aligned with the world.
struct AlignedBox {
  Vec3 lo, hi;
};

// The distance between two world-aligned boxes: no more than that between anything inside them.
double box_gap(const AlignedBox& a, const AlignedBox& b);

class ClearanceMap {
 public:
  // Appends to `out` the box of every obstacle that may lie within `region`.
  using Gather = std::function<void(const AlignedBox& region, std::vector<AlignedBox>& out)>;

  // The grid covers `extent` in cubes of side `cell` [m]; bounds are capped at `cap` [m].
  ClearanceMap(const AlignedBox& extent, double cell, double cap, Gather gather);

  // A lower bound on the distance from box `b` to every obstacle, at most cap(); 0 where `b`
  // leaves the grid, and 0 as soon as the scan finds the bound would be at most `enough` (the
  // caller has a better way there).
  double lower_bound(const AlignedBox& b, double enough);
  // An obstacle with box `b` has appeared (Gather already lists it).
  void add(const AlignedBox& b);

  double cap() const { return cap_; }

 private:
  static constexpr int kBlock = 8;  // cubes per block edge
  struct Block {
    std::unique_ptr<float[]> d;  // kBlock³ bounds, x fastest; null until built
    float least = 0.0f;          // the least of them
  };
  Block& built(int bx, int by, int bz);
  void build(Block& block, int bx, int by, int bz);
  // The squared gap along each axis between each cube of a block (its box) and obstacle `o`.
  void axis_gaps(const AlignedBox& block, const AlignedBox& o, double g[3][kBlock]) const;
  AlignedBox cube(int ix, int iy, int iz) const;
  AlignedBox block_box(int bx, int by, int bz) const;
  // The cube index range [i0, i1] along each axis that box `b` covers; false if it leaves the grid.
  bool cover(const AlignedBox& b, int i0[3], int i1[3]) const;
  // Stored bounds are rounded down from their double value.
  static float down(double d);

  Vec3 origin_;
  double cell_, cap_;
  int n_[3];   // cubes per axis
  int nb_[3];  // blocks per axis
  std::vector<Block> blocks_;
  Gather gather_;
  std::vector<AlignedBox> scratch_;
};

}  // namespace mortar::execute::internal
