#pragma once
// The order a group said without an order ("the red ones", "the grey pavers") is picked in:
// what lies on top of a pile before what it lies on, else the scene's order. A group the user
// did not order must not be refused because the first one named lies under another.
#include <string>
#include <vector>

#include "mortar/scene/scene.hpp"

namespace mortar::interpret::internal {

// `names` reordered (stably) so that each one comes after the objects lying on it.
void order_for_picking(const scene::Scene& scene, std::vector<std::string>& names);

}  // namespace mortar::interpret::internal
