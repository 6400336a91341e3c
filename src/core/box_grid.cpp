#include "mortar/core/box_grid.hpp"

#include <algorithm>
#include <cmath>

namespace mortar {

namespace {

constexpr std::int64_t kLimit = (1 << 20) - 1;  // cells per axis either side of the origin
constexpr std::int64_t kMaxCells = 512;         // a box over more cells than this is "large"

std::int64_t cell_index(double v, double cell) {
  const double c = std::floor(v / cell);
  if (!(c > -static_cast<double>(kLimit))) return -kLimit;  // also NaN
  if (c > static_cast<double>(kLimit)) return kLimit;
  return static_cast<std::int64_t>(c);
}

std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kLimit + 1); };  // 21 bits each
  return (u(x) << 42) | (u(y) << 21) | u(z);
}

}  // namespace

BoxGrid::Span BoxGrid::span_of(const Box& b) const {
  Span s{};
  const Vec3 c = b.centre();
  const Vec3 axes[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  for (int k = 0; k < 3; ++k) {
    const double r = b.half_extent_along(axes[k]) + pad_;
    s.lo[k] = cell_index(c[k] - r, cell_);
    s.hi[k] = cell_index(c[k] + r, cell_);
  }
  return s;
}

BoxGrid::BoxGrid(const std::vector<Box>& boxes, double pad) : pad_(pad) {
  // Cells about twice the typical box, so a typical box meets a handful of cells.
  if (!boxes.empty()) {
    std::vector<double> extents;
    extents.reserve(boxes.size());
    for (const Box& b : boxes) extents.push_back(b.size.maxCoeff());
    std::nth_element(extents.begin(), extents.begin() + static_cast<std::ptrdiff_t>(extents.size() / 2), extents.end());
    const double median = extents[extents.size() / 2];
    cell_ = std::isfinite(median) ? std::clamp(2.0 * median, 0.02, 10.0) : 0.25;
  }
  spans_.reserve(boxes.size());
  large_flag_.assign(boxes.size(), false);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Span s = span_of(boxes[i]);
    spans_.push_back(s);
    std::int64_t count = 1;
    for (int k = 0; k < 3; ++k) count *= std::min<std::int64_t>(s.hi[k] - s.lo[k] + 1, kMaxCells + 1);
    if (count > kMaxCells) {
      large_flag_[i] = true;
      large_.push_back(i);
      continue;
    }
    for (std::int64_t x = s.lo[0]; x <= s.hi[0]; ++x)
      for (std::int64_t y = s.lo[1]; y <= s.hi[1]; ++y)
        for (std::int64_t z = s.lo[2]; z <= s.hi[2]; ++z) cells_[key(x, y, z)].push_back(i);
  }
}

std::vector<std::size_t> BoxGrid::near(std::size_t i) const {
  std::vector<std::size_t> out(large_.begin(), large_.end());
  if (large_flag_[i]) {
    // A large box is near everything whose span meets its own.
    const Span& a = spans_[i];
    for (std::size_t k = 0; k < spans_.size(); ++k) {
      const Span& b = spans_[k];
      bool meet = true;
      for (int d = 0; d < 3; ++d) meet = meet && b.lo[d] <= a.hi[d] && a.lo[d] <= b.hi[d];
      if (meet) out.push_back(k);
    }
  } else {
    const Span& s = spans_[i];
    for (std::int64_t x = s.lo[0]; x <= s.hi[0]; ++x)
      for (std::int64_t y = s.lo[1]; y <= s.hi[1]; ++y)
        for (std::int64_t z = s.lo[2]; z <= s.hi[2]; ++z) {
          const auto it = cells_.find(key(x, y, z));
          if (it != cells_.end()) out.insert(out.end(), it->second.begin(), it->second.end());
        }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  out.erase(std::remove(out.begin(), out.end(), i), out.end());
  return out;
}

}  // namespace mortar
