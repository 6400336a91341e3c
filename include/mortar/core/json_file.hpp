#pragma once
// Reading an untrusted JSON file: a missing file or broken JSON becomes a diagnostic with the
// line and column where parsing stopped, never an exception (see json_text.hpp).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "mortar/core/diagnostics.hpp"

namespace mortar {

// The parsed document, or nullopt with the problem in `diag` (path "").
std::optional<nlohmann::json> read_json_file(const std::string& path, Diagnostics& diag);

}  // namespace mortar
