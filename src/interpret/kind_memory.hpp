#pragma once
// Follow-ups name no kind: "now put one on top of that", "and one more", "spread them out".
// The kind is the one the plan used last, as a person would take it, instead of asking
// "beams or blocks?" right after a turn that used blocks.
#include <string>
#include <vector>

#include "mortar/interpret/interpreter.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

// Of the candidate kinds, the one the last planned task placed, when it is one of them;
// else the candidates as they are.
std::vector<std::string> kind_just_used(const Context& ctx, const SceneIndex& index,
                                        const std::vector<std::string>& cands);

}  // namespace mortar::interpret::internal
