#pragma once
// The symbolic component: primitives → placements, deterministically, in the reference
// object's frame (the paper's equations 1–3), then checked: every object on its support, no
// overlaps, enough objects, pick order top-first, build order bottom-up.
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/primitives/primitives.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::plan {

// A change made by one primitive, in words ("Moved the wall (9 bricks) 0.10 m backward").
struct Applied {
  Layout layout;
  std::string message;
};

// Applies one primitive that is not UNDO/RESET to `layout` (copy in, copy out).
Expected<Applied> apply_primitive(const Layout& layout, const primitives::Primitive& p,
                                  const scene::Scene& scene);

// The final geometry checks of a layout, replayed placement by placement.
Status check_layout(const Layout& layout, const scene::Scene& scene);

// The object names a selection means in the current layout (and, for objects not yet planned,
// in the scene). Fails with a sentence when it matches nothing.
Expected<std::vector<std::string>> select_objects(const Layout& layout,
                                                  const primitives::Selection& sel,
                                                  const scene::Scene& scene);

// The answer to a question about the plan or the scene, in words (CONTRACT §4); the layout is
// not changed. Fails only when the question names nothing there is.
Expected<std::string> answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene);

}  // namespace mortar::plan
