#pragma once
// A new structure placed by one that stands: "start a second wall behind the existing one,
// same length, one course for now". Its kind, table and (when said) length or height come from
// the standing one; it goes on the side named.
#include <optional>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> beside_standing(TaskFrame& f);

}  // namespace mortar::interpret::internal
