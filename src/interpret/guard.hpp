#pragma once
// What the interpreter refuses before trying to understand: empty or overlong input, control
// characters, attempts to override its rules, and raw coordinates, poses or joint angles.
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

inline constexpr std::size_t kMaxUtteranceChars = 1000;

// A plain-language reason when the raw text must be rejected as it stands.
std::optional<std::string> check_raw_text(std::string_view text);
// A reason when the words try to override the rules or give coordinates/joint values. The
// words of a scene name are not read as commands: "the drop table" names Drop_Table.
std::optional<std::string> check_words(const Analysis& a);

}  // namespace mortar::interpret::internal
