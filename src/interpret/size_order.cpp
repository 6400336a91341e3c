#include "size_order.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

namespace {

bool large_word(const std::string& r) {
  return r == "largest" || r == "biggest" || r == "heaviest" || r == "widest" || r == "larger" || r == "bigger" ||
         r == "big" || r == "large";
}

bool small_word(const std::string& r) {
  return r == "smallest" || r == "littlest" || r == "tiniest" || r == "lightest" || r == "narrowest" ||
         r == "smaller" || r == "small" || r == "little";
}

// Where in the tower the words after k put it: +1 bottom, -1 top, 0 neither.
int place_after(const Analysis& a, std::size_t k) {
  for (std::size_t j = k + 1; j < a.size() && j <= k + 4; ++j) {
    const std::string& r = a.raw(j);
    if (r == "bottom" || r == "base" || r == "first" || r == "underneath" || r == "lowest" || r == "down") return 1;
    if ((r == "top" && a.raw(j + 1) != "of") || r == "last" || r == "uppermost" || r == "up") return -1;
    if (r == "," || r == "and" || r == "then") break;
  }
  return 0;
}

}  // namespace

int size_order(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    const int large = large_word(r) ? 1 : small_word(r) ? -1 : 0;
    if (large == 0) continue;
    // "the biggest on the bottom", "smallest first", "large ones at the base"
    const int at = place_after(a, k);
    if (at != 0) return large * at;
  }
  // "by size", "in order of size": the largest at the bottom
  if (a.has_seq("by size") || a.has_seq("of size") || a.has_seq("size order")) return 1;
  return 0;
}

void sort_by_size(const Analysis& a, std::vector<std::string>& names, int dir) {
  const auto& scene = a.index->scene();
  auto volume = [&](const std::string& n) {
    const scene::Object* o = scene.find(n);
    return o ? o->size.x() * o->size.y() * o->size.z() : 0.0;
  };
  std::stable_sort(names.begin(), names.end(), [&](const std::string& x, const std::string& y) {
    return dir > 0 ? volume(x) > volume(y) + 1e-9 : volume(x) + 1e-9 < volume(y);
  });
}

}  // namespace mortar::interpret::internal
