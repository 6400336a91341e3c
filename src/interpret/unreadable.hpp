#pragma once
// What to tell the user when a program a filler built fails the schema: the part of the request
// that could not be read ("how many", "where they go"), never the schema's own path or words.
#include <string>

#include "mortar/core/diagnostics.hpp"

namespace mortar::interpret::internal {

std::string unreadable_message(const Diagnostics& diag);

}  // namespace mortar::interpret::internal
