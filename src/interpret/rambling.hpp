#pragma once
// Long spoken turns read as the request they state (issue 9: rambling speech): fillers, hedges
// and politeness around it ("right, so, what I'd like you to do, if you can, is …, ok?"),
// asides ("— careful, they're heavy —"), self-corrections where the last word wins ("three, no,
// make that four courses", "on table 1, sorry, table 2", "the other way round"), and a few
// spoken ways of ordering steps ("after you've …, …", "two things. one, … two, …").
#include <string>
#include <string_view>
#include <vector>

#include "draft.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

// The tokens of `text` without fillers, hedges, politeness and spoken step markers; dashes that
// set off a phrase become brackets around it. Needs no scene (fillers.cpp).
std::vector<std::string> without_fillers(std::string_view text);

// The request the turn states: without_fillers, then asides (bracketed phrases that name
// nothing here) dropped and self-corrections applied. The text unchanged when none of that
// is there, so that a plain request is read exactly as typed.
std::string plain_request(std::string_view text, const SceneIndex& index, const Context& ctx);

}  // namespace mortar::interpret::internal
