#pragma once
// Several towers in one request: "two towers of three", "three stacks of 2 bricks", "a stack
// of two on each corner of the desk". Each tower goes to its own place on the target (its
// halves, its middle, its corners), so they stand apart.
#include <optional>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> several_towers(TaskFrame& f);

}  // namespace mortar::interpret::internal
