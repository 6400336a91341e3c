#pragma once
// Which supply a task takes from when the words name none and several hold the kind: a
// standing structure (a wall on a work table) is no supply; "any bricks will do", "mix the
// colours", "whatever's handy" leave the choice to the planner (any supply, several if need
// be); when all of them together hold fewer than the task needs, the planner's refusal in
// numbers beats asking which one.
#include <optional>
#include <string>
#include <vector>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

// True when the words say the supply does not matter ("any bricks", "mix them", "whatever").
bool says_any_supply(const Analysis& a);

// `cands` without the work tables whose objects of `type` form a standing structure (when a
// supply remains).
std::vector<std::string> without_standing(const SceneIndex& idx, const std::string& type,
                                          std::vector<std::string> cands);

// After the slot filler: `question` (which supply?) unless the program needs more objects of
// `type` than any one of `cands` holds; then the program without a source: the planner takes
// from several, or refuses with the numbers when all of them hold too few.
Interpretation ask_supply_or_count(const TaskFrame& f, Interpretation r, const Interpretation& question,
                                   const std::vector<std::string>& cands);

}  // namespace mortar::interpret::internal
