#pragma once
// "stack the white one on the blue one on the red one - the small ones", "stack the big blocks
// with the red one at the bottom": a group said in the same sentence says which of several
// alike objects a singular phrase means.
#include <optional>
#include <string>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The one object of `m`'s candidates that a plural group of the same kind, named elsewhere in
// the words ("the small ones", "the big blocks"), also holds; nothing when no group, or the
// groups leave none or several.
std::optional<std::string> narrowed_by_group(const Analysis& a, const Mention& m);

// "the white one on the blue one on the red one - the small ones", "put the blue one on the red
// one, the big ones": a group said last, after a comma or dash, that holds every object named
// before it only says which they are. Such groups are taken out of `narrowed`.
void drop_qualifying_groups(const Analysis& a, std::vector<Mention>& narrowed);

}  // namespace mortar::interpret::internal
