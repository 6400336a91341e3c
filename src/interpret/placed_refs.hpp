#pragma once
// "make a row of 4, then put a grey one on top of the last one", "stack three and put the red
// block on it": a later clause that puts something on or beside an object the clause before
// placed, when the words name it by its place in that structure (first, last, middle, the top,
// each of them) or by a pronoun before its name is known. The clause is read with a stand-in
// place, and the PLACE it gives then points at that earlier placement (on_top_of_placed /
// next_to_placed), which the planner resolves.
#include <optional>
#include <string>
#include <string_view>

#include "analysis.hpp"

namespace mortar::interpret::internal {

struct PlacedRewrite {
  std::string text;         // the clause with the reference replaced by "on <stand_in>"
  std::string stand_in;     // the surface named instead of the reference
  nlohmann::json ref;       // {which | index}
  bool beside = false;      // next to it, not on top of it
  int each = 0;             // "on each of them": one PLACE per earlier placement
  std::string question;     // when the reference cannot be told apart: ask this
};

// True when the words put something on or beside a reference such as "the last one", "it",
// "the stack", "each of them" (a later clause that builds on the one before).
bool names_placed_reference(std::string_view text);

// The rewrite when the plan's last task is what the reference points at, else nullopt.
std::optional<PlacedRewrite> placed_reference(std::string_view text, const Context& ctx, const SceneIndex& index);

// The program read from the rewritten text, pointed at the earlier placement(s).
Interpretation apply_placed(Interpretation r, const PlacedRewrite& pr, const SceneIndex& index);

}  // namespace mortar::interpret::internal
