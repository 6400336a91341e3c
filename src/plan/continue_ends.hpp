#pragma once
// Which end of a standing row or wall grows, when CONTINUE lengthens it ("one more on the left",
// "one at each end", "one brick longer"): the end the words name, checked against the table's
// edges; without a named end the far one, or the other when only that one has room.
#include "mortar/core/expected.hpp"
#include "mortar/primitives/primitives.hpp"
#include "structure.hpp"
#include "surface.hpp"

namespace mortar::plan::internal {

struct Ends {
  bool start = false;  // the left (or front) end: before the first object of each course
  bool far = false;    // the right (or back) end
};

// The ends that take `add` more objects, or a sentence in the structure's terms (how long it
// would be, which edge it would hang over, how many fit there) when the end asked for has no room.
Expected<Ends> ends_to_grow(const primitives::Continue& c, const Structure& st, int add, const Surface& s);

}  // namespace mortar::plan::internal
