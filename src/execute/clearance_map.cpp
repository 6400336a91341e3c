// The clearance map: blocks of 8³ cubes, built on first use from the obstacles near them.
#include "clearance_map.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::execute::internal {

namespace {
// What a returned bound is lowered by, for the rounding of cube edges and of the stored floats [m].
constexpr double kSlack = 1e-6;

// The gap along one axis between [a0, a1] and [b0, b1] (0 where they overlap).
double axis_gap(double a0, double a1, double b0, double b1) { return std::max({b0 - a1, a0 - b1, 0.0}); }
}  // namespace

double box_gap(const AlignedBox& a, const AlignedBox& b) {
  const Vec3 gap = (b.lo - a.hi).cwiseMax(a.lo - b.hi).cwiseMax(Vec3::Zero());
  return gap.norm();
}

ClearanceMap::ClearanceMap(const AlignedBox& extent, double cell, double cap, Gather gather)
    : origin_(extent.lo), cell_(cell), cap_(cap), gather_(std::move(gather)) {
  std::size_t blocks = 1;
  for (int a = 0; a < 3; ++a) {
    nb_[a] = std::max(1, static_cast<int>(std::ceil((extent.hi[a] - extent.lo[a]) / (cell * kBlock))));
    n_[a] = nb_[a] * kBlock;
    blocks *= static_cast<std::size_t>(nb_[a]);
  }
  blocks_.resize(blocks);
}

float ClearanceMap::down(double d) {
  float f = static_cast<float>(d);
  if (static_cast<double>(f) > d) f = std::nextafter(f, 0.0f);
  return f;
}

void ClearanceMap::axis_gaps(const AlignedBox& block, const AlignedBox& o, double g[3][kBlock]) const {
  for (int a = 0; a < 3; ++a) {
    for (int i = 0; i < kBlock; ++i) {
      const double lo = block.lo[a] + cell_ * i;
      const double gap = axis_gap(lo, lo + cell_, o.lo[a], o.hi[a]);
      g[a][i] = gap * gap;
    }
  }
}

AlignedBox ClearanceMap::cube(int ix, int iy, int iz) const {
  const Vec3 lo = origin_ + cell_ * Vec3(ix, iy, iz);
  return {lo, lo + Vec3::Constant(cell_)};
}

AlignedBox ClearanceMap::block_box(int bx, int by, int bz) const {
  const AlignedBox first = cube(bx * kBlock, by * kBlock, bz * kBlock);
  return {first.lo, first.lo + Vec3::Constant(cell_ * kBlock)};
}

bool ClearanceMap::cover(const AlignedBox& b, int i0[3], int i1[3]) const {
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor((b.lo[a] - origin_[a]) / cell_);
    const double hi = std::floor((b.hi[a] - origin_[a]) / cell_);
    if (!(lo >= 0.0) || !(hi < n_[a])) return false;  // also refuses NaN
    i0[a] = static_cast<int>(lo);
    i1[a] = static_cast<int>(hi);
  }
  return true;
}

ClearanceMap::Block& ClearanceMap::built(int bx, int by, int bz) {
  Block& block = blocks_[(static_cast<std::size_t>(bz) * static_cast<std::size_t>(nb_[1]) + static_cast<std::size_t>(by)) *
                             static_cast<std::size_t>(nb_[0]) +
                         static_cast<std::size_t>(bx)];
  if (!block.d) build(block, bx, by, bz);
  return block;
}

void ClearanceMap::build(Block& block, int bx, int by, int bz) {
  constexpr int K = kBlock;
  const AlignedBox box = block_box(bx, by, bz);
  scratch_.clear();
  gather_({box.lo - Vec3::Constant(cap_), box.hi + Vec3::Constant(cap_)}, scratch_);
  // The least squared gap of each cube to any obstacle, from the gaps along each axis.
  double d2[K * K * K];
  std::fill(d2, d2 + K * K * K, cap_ * cap_);
  for (const AlignedBox& o : scratch_) {
    if (box_gap(box, o) >= cap_) continue;
    double g[3][K];
    axis_gaps(box, o, g);
    double* d = d2;
    for (int z = 0; z < K; ++z) {
      for (int y = 0; y < K; ++y) {
        const double yz = g[1][y] + g[2][z];
        for (int x = 0; x < K; ++x, ++d) *d = std::min(*d, g[0][x] + yz);
      }
    }
  }
  block.d = std::make_unique<float[]>(K * K * K);
  float least = static_cast<float>(cap_);
  for (int k = 0; k < K * K * K; ++k) {
    block.d[k] = down(std::sqrt(d2[k]));
    least = std::min(least, block.d[k]);
  }
  block.least = least;
}

double ClearanceMap::lower_bound(const AlignedBox& b, double enough) {
  constexpr int K = kBlock;
  int i0[3], i1[3];
  if (!cover(b, i0, i1)) return 0.0;
  double best = cap_;
  for (int bz = i0[2] / K; bz <= i1[2] / K; ++bz) {
    for (int by = i0[1] / K; by <= i1[1] / K; ++by) {
      for (int bx = i0[0] / K; bx <= i1[0] / K; ++bx) {
        const Block& block = built(bx, by, bz);
        if (block.least >= best) continue;
        const int x0 = std::max(i0[0] - bx * K, 0), x1 = std::min(i1[0] - bx * K, K - 1);
        const int y0 = std::max(i0[1] - by * K, 0), y1 = std::min(i1[1] - by * K, K - 1);
        const int z0 = std::max(i0[2] - bz * K, 0), z1 = std::min(i1[2] - bz * K, K - 1);
        for (int z = z0; z <= z1; ++z) {
          for (int y = y0; y <= y1; ++y) {
            const float* row = &block.d[(z * K + y) * K];
            for (int x = x0; x <= x1; ++x) best = std::min(best, static_cast<double>(row[x]));
          }
        }
        if (best <= enough) return 0.0;  // the rest might lower it further: no bound
      }
    }
  }
  return std::max(0.0, best - kSlack);
}

void ClearanceMap::add(const AlignedBox& b) {
  constexpr int K = kBlock;
  int i0[3], i1[3];
  for (int a = 0; a < 3; ++a) {
    i0[a] = std::clamp(static_cast<int>(std::floor((b.lo[a] - cap_ - origin_[a]) / cell_)), 0, n_[a] - 1);
    i1[a] = std::clamp(static_cast<int>(std::floor((b.hi[a] + cap_ - origin_[a]) / cell_)), 0, n_[a] - 1);
  }
  for (int bz = i0[2] / K; bz <= i1[2] / K; ++bz) {
    for (int by = i0[1] / K; by <= i1[1] / K; ++by) {
      for (int bx = i0[0] / K; bx <= i1[0] / K; ++bx) {
        Block& block = blocks_[(static_cast<std::size_t>(bz) * static_cast<std::size_t>(nb_[1]) +
                                static_cast<std::size_t>(by)) *
                                   static_cast<std::size_t>(nb_[0]) +
                               static_cast<std::size_t>(bx)];
        if (!block.d) continue;  // built later, from the obstacles as they are then
        const AlignedBox box = block_box(bx, by, bz);
        if (box_gap(box, b) >= cap_) continue;
        double g[3][K];
        axis_gaps(box, b, g);
        float* d = block.d.get();
        for (int z = 0; z < K; ++z) {
          for (int y = 0; y < K; ++y) {
            const double yz = g[1][y] + g[2][z];
            for (int x = 0; x < K; ++x, ++d) {
              const double d2 = g[0][x] + yz;
              if (d2 < static_cast<double>(*d) * static_cast<double>(*d)) *d = std::min(*d, down(std::sqrt(d2)));
            }
          }
        }
        block.least = *std::min_element(block.d.get(), block.d.get() + K * K * K);
      }
    }
  }
}

}  // namespace mortar::execute::internal
