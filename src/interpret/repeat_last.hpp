#pragma once
// One more of what the last turn did, said with nothing but "another": "and another" after a
// course was added adds one more course; "one more on top" after a single object was put down
// puts the next one on it; "now another one, 30 cm in front of it" puts the next one there,
// and "and a third, same spacing" once more beyond that.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The last turn's CONTINUE once more, when the words ask for another and say nothing else.
std::optional<Interpretation> another_continue(const Analysis& a);

// One more of the kind the last PLACE put down: on top of it, or beside it on the side said
// (with the gap said), or as the last PLACE beside one was, beside the one it put.
std::optional<Interpretation> another_place(const Analysis& a);

}  // namespace mortar::interpret::internal
