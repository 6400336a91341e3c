#pragma once
// Task primitives → placements: the paper's eq. 2–3, laid out in the target's own frame.
#include "mortar/plan/planner.hpp"

namespace mortar::plan::internal {

Expected<Applied> expand(const Layout& layout, const primitives::Wall& w, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Grid& g, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Linear& l, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Stack& s, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Place& p, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Continue& c, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Arc& a, const scene::Scene& scene);      // arc.cpp
Expected<Applied> expand(const Layout& layout, const primitives::Stepped& s, const scene::Scene& scene);  // stepped.cpp

}  // namespace mortar::plan::internal
