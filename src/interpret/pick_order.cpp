#include "pick_order.hpp"

#include <algorithm>
#include <map>

namespace mortar::interpret::internal {

void order_for_picking(const scene::Scene& scene, std::vector<std::string>& names) {
  std::map<std::string, int, std::less<>> above;  // how many objects lie on each, up its pile
  for (const auto& n : names) above[n] = 0;
  for (const auto& o : scene.objects()) {
    for (const auto& under : scene.support_chain(o.name)) {
      if (auto it = above.find(under); it != above.end() && under != o.name) ++it->second;
    }
  }
  std::stable_sort(names.begin(), names.end(),
                   [&](const std::string& x, const std::string& y) { return above[x] < above[y]; });
}

}  // namespace mortar::interpret::internal
