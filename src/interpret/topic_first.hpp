#pragma once
// "the red block, stick it on the green one", "those two bricks - put them on the cart": the
// object said first, then the request about it with a pronoun (a topic put first).
#include <optional>
#include <string>
#include <string_view>

namespace mortar::interpret::internal {

// The words with the topic put in the pronoun's place ("stick the red block on the green one"),
// or nothing when the turn does not start with a topic taken up by "it" or "them".
std::optional<std::string> with_topic_in_place(std::string_view text);

}  // namespace mortar::interpret::internal
