#pragma once
// "put C on A, then move E next to the tower", "put D on the stack": a tower the plan built by
// putting objects on one another (no STACK task) is named by the object at its foot or its top.
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The words with "the tower" / "the stack" / "the pile" said as the object it means in that
// place: its top after "on" / "onto" / "on top of", its foot after "next to", "beside" and the
// like. Nothing when the plan holds no such tower or the words do not name it so.
std::optional<std::string> tower_as_object(std::string_view text, const Context& ctx, const SceneIndex& index);

}  // namespace mortar::interpret::internal
