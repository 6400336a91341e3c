#pragma once
// Words in a turn that ask for nothing to be planned (issue 9: voices): a negated command said
// alone ("don't move the grey one"), a person as the place ("bring me the red block": there is
// no "me" here to put it on), and statements between commands ("stack the green cube on the blue
// cube, the blue one's on the left, …": the middle clause describes, it is no placement).
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// "Don't move the grey one.", "do not touch the bricks": what the turn leaves alone, said back,
// when that is all the turn says; nothing otherwise.
std::optional<std::string> only_left_alone(std::string_view text, const SceneIndex& index);

// "bring me the red block", "hand me a brick": the question where to put it when the turn
// names no surface, or nothing.
std::optional<Interpretation> hands_to_a_person(std::string_view text, const SceneIndex& index, const Context& ctx);

// The text without statements set off by commas after the command ("…, the blue one's on the
// left, …", "…, it is at the back, …"), or the text unchanged.
std::string without_statements(std::string_view text);

}  // namespace mortar::interpret::internal
