#pragma once
// The check every utterance passes where it enters a session, before any interpreter (built-in
// or language model) reads it: it must be UTF-8 text, not empty, and hold no number too large to
// mean anything on a building site. A failed check is a refused turn that says why in words.
#include <optional>
#include <string>
#include <string_view>

namespace mortar::session::internal {

// Numbers above this are refused whole ("1e309", "10000000000 mm"), never cut or rounded.
inline constexpr double kMaxUtteranceNumber = 1e9;

// Why the utterance cannot be interpreted (a sentence for the turn's message), or nullopt.
std::optional<std::string> utterance_problem(std::string_view text);

}  // namespace mortar::session::internal
