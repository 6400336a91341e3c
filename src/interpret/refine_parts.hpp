#pragma once
// Which part of the planned arrangement a refinement means: "the last two", "the first one",
// "the left half", "the right tower", "the two on the left", "the red one". The planner resolves
// the part by where the objects stand (primitives::Selection::By::kPart), so the words only
// say which side, which end and how many.
#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The selection a part phrase names, when something is planned.
std::optional<nlohmann::json> part_selection(const Analysis& a);

// Word i is a side word naming a part ("left" in "the left one", "the left half", "the two on
// the left"), not a direction of moving.
bool side_names_part(const Analysis& a, std::size_t i);

// "closer to table 2", "away from the pallet", "left relative to table 2", "table 2's left": the
// table is where a shift points or the frame it is measured in, not a new place to build.
bool names_goal_or_frame(const Analysis& a, const Mention& m);

// "the top course", "the bottom layer" while a wall or stack is planned: a course of the plan,
// not the top layer of what stands in the scene.
bool names_planned_course(std::string_view text, const Context& ctx);

}  // namespace mortar::interpret::internal
