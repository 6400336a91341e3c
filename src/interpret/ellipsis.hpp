#pragma once
// "Then put a yellow brick on top, and after that another red one": a later step said as only its
// objects takes the verb and the place of the step before (issue 9: sequences, nothing dropped).
#include <string>

namespace mortar::interpret::internal {

// The clause with the verb and the place of `before` ("put another red one on top"), or the
// clause unchanged when it has a verb or a place of its own, names no object with an article,
// or `before` has no verb and place to lend.
std::string with_verb_and_place_of_before(const std::string& clause, const std::string& before);

}  // namespace mortar::interpret::internal
