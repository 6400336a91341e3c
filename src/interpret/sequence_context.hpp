#pragma once
// What a later clause of a sequence takes from the clauses before it (issue 9: sequences).
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// "two studs at the left end of table 2, then two noggins at the right end": a clause that puts
// objects of its own at a spot of a surface it does not name means the surface the clause
// before built on. The clause with that surface said after the spot ("at the right end of
// Table_2"), or the clause unchanged.
std::string with_surface_of_before(const std::string& clause, const nlohmann::json& before, const SceneIndex& index,
                                   const Context& ctx);

// "stack two studs at the left end, then two noggins at the right end", "a paver in each corner,
// then one in the middle": a later clause said without a verb, starting with a count, takes the
// verb of the clause before, and a bare count before a place takes the kind of object the
// clause before named. The clause completed, or unchanged.
std::string with_verb_of_before(const std::string& clause, const std::string& before, const SceneIndex& index,
                                const Context& ctx);

// "red cube on black cube, green cube on white cube": pairs said with no verb, one after the
// other, each a placement of its own. The turn with "put" before each pair and a full stop
// between them, or nothing when it is not made of such pairs.
std::optional<std::string> terse_pairs(std::string_view text, const SceneIndex& index, const Context& ctx);

}  // namespace mortar::interpret::internal
