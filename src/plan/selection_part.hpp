#pragma once
// "the left half", "the last two", "the right one" of the plan: some of its objects, by where
// they stand on the table or when they were placed (primitives::Selection::By::kPart).
#include <string>
#include <vector>

#include "mortar/plan/layout.hpp"
#include "mortar/plan/planner.hpp"

namespace mortar::plan::internal {

Expected<std::vector<std::string>> select_part(const Layout& layout, const primitives::Selection& sel,
                                               const scene::Scene& scene);

}  // namespace mortar::plan::internal
