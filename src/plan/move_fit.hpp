#pragma once
// Whether objects shifted as a whole stay on the table they stand on. A shift that takes them
// past an edge is refused in the user's terms (the edge, how far over, how far would fit)
// before any single object's support check could say only that one of them would float.
#include <optional>
#include <string>
#include <vector>

#include "mortar/plan/planner.hpp"

namespace mortar::plan::internal {

// `idx` are the moved placements, already at their new poses; `shift_W` is the move they made;
// `what` names them ("the selection (6 objects)"). The refusal, or nothing when every one of
// them still stands within the top of the floor-standing table under it.
std::optional<Error> past_table_edge(const Layout& layout, const std::vector<std::size_t>& idx, const Vec3& shift_W,
                                     const std::string& what, const scene::Scene& scene);

}  // namespace mortar::plan::internal
