#pragma once
// Words that point ("there", "here", "it", "that one") with nothing to point at get a question,
// not a guess: "put it there" with nothing planned and no place named asks where and what.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> unresolved_pointing(const Analysis& a);

// "put this one on top of that pile" with nothing said or planned before: asked before any
// reading of a standing structure or a repeat can guess what "this one" is.
std::optional<Interpretation> points_at_nothing(const Analysis& a);

// "do the same on Table B", "again", "make it taller", "another one like that" before anything
// was planned: there is no earlier action or structure to point back at, so ask what to build.
std::optional<Interpretation> repeat_with_nothing_before(const Analysis& a);

// "the same again on Table 3", "another one like it on the high table", "repeat on table b":
// the last structure of the plan once more, as it was asked for, on the surface named (its
// objects from the supply, not the ones it already uses).
std::optional<Interpretation> repeat_on_another_surface(const Analysis& a);

// True when the words ask for the last structure again on a surface they name ("then the
// same again on bench 2"): in a sequence, a clause of its own.
bool repeats_on_a_surface(const Analysis& a);

}  // namespace mortar::interpret::internal
