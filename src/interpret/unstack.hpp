#pragma once
// Taking the top object off a planned tower: "take off the top one", "remove the top cube",
// "lift the top one off the tower". It goes down on the table the tower stands on.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> take_off_top(const Analysis& a);

// "take block 1 back off", "remove the red block again": the objects the last step placed,
// named, go back: the last step is undone (every one of them must be named, and nothing an
// earlier step placed).
std::optional<Interpretation> take_back_last(const Analysis& a);

// "take away the rightmost brick", "get rid of the last one on the right": one object out of
// what is planned, which no primitive says yet; a refusal that says what works instead,
// never a guess (a tower's top one goes by take_off_top, a course by the structure's change).
std::optional<Interpretation> remove_one_planned(const Analysis& a);

// "move the leftmost one 5 cm forward", "turn the one at the end": one of what was just planned
// picked by where the plan puts it, which the words cannot resolve (the interpreter sees the
// scene, not the planned poses): ask which, naming the planned objects, rather than change all.
std::optional<Interpretation> extreme_of_planned(const Analysis& a);

}  // namespace mortar::interpret::internal
