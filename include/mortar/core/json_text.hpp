#pragma once
// Parsing untrusted JSON text (a scene or session file, an HTTP body, a language model's reply):
// every problem becomes a diagnostic that says where it is — line and column, and the field for
// a repeated key — never an exception. Beyond the JSON grammar (RFC 8259) it refuses what readers
// disagree on or what hides content: a byte order mark, a NUL byte, a key given twice in one
// object, a number too large for a double (1e309), and nesting deeper than kMaxJsonDepth.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "mortar/core/diagnostics.hpp"

namespace mortar {

inline constexpr std::size_t kMaxJsonDepth = 128;

// The document, or nullopt with the problems in `diag` (path "" for the text as a whole, else
// the field, e.g. "objects[2]").
std::optional<nlohmann::json> parse_json_text(std::string_view text, Diagnostics& diag);

// "line 3, column 14" of the byte at `offset` (0-based) in `text`; columns count characters.
std::string text_position(std::string_view text, std::size_t offset);

}  // namespace mortar
