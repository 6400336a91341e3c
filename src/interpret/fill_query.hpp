#pragma once
// Questions about the plan or the scene (CONTRACT §4): "how many cubes are on the bench?", "how
// tall will it be?", "is there room for another course?", "which bricks are still on the
// pallet?", "will it fit?", "can the robot reach the high table?" become a QUERY, answered in
// words by the session with the plan unchanged. A request put as a question ("could you lay
// one more course, please?") is no question.
#include <optional>

#include "analysis.hpp"

namespace mortar::interpret::internal {

// The QUERY for a question, or nothing when the words are no question.
std::optional<Interpretation> read_query(const Analysis& a);

// True when the words put a question ("how tall will it be?", "tell me how many are left"): in
// a sequence ("build …, then how tall will it be?"), a clause of its own, asked of the plan
// the clauses before it leave.
bool asks_a_question(const Analysis& a);

}  // namespace mortar::interpret::internal
