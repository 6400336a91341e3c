#pragma once
// Towers in a stated order: "X on Y on Z", "black at the bottom, white in the middle, red on
// top", "green first, then blue, then red", "crimson on the navy one, then the lime one on top",
// "four cubes, black at the base, white at the top, anything in between". The order is read
// bottom to top; a tower whose bottom already stands where the tower goes keeps it there.
#include <optional>
#include <string>
#include <vector>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

// The program for an ordered tower, or nothing when the words give no order of named objects.
std::optional<Interpretation> ordered_tower(TaskFrame& f);

// The program that piles `names` (bottom first) into one tower: the bottom stays where it
// stands unless `target` (with `anchor`) says where the tower goes.
nlohmann::json tower_program(const std::vector<std::string>& names, const std::string& target,
                             const std::string& anchor);

// Objects of `type` on `support` that nothing else lies on, in scene order, without `skip`.
std::vector<std::string> free_objects(const Analysis& a, const std::string& type, const std::string& support,
                                      const std::vector<std::string>& skip);

}  // namespace mortar::interpret::internal
