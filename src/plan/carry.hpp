#pragma once
// Moving a tower moves the whole tower: when a refinement moves objects the plan set on top of
// an object that still stands where it stood ("stack the white block on the yellow one", then
// "move that little tower 20 cm"), that base goes along, or the top would float.
#include <string>
#include <vector>

#include "mortar/plan/layout.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::plan::internal {

// The standing objects under `names` that must move with them. An object is carried when a
// selected placement sets its object down on it, it is a piece that can be moved (it has a support,
// nothing of the scene stands on it, it is no flat tile), and it is not already in the plan or
// the selection.
std::vector<std::string> carried_bases(const Layout& layout, const std::vector<std::string>& names,
                                       const scene::Scene& scene);

// Puts each carried base's placement before the first placement set down on it, so the base
// is in its new spot before anything goes on it. `scene` gives the sizes.
void order_carried_first(Layout& layout, const std::vector<std::string>& bases, const scene::Scene& scene);

}  // namespace mortar::plan::internal
