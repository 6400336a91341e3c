#pragma once
// Quantities counted from the scene: "all the cubes except the red ones", "all but two of the
// bricks", "half the bricks", "two thirds of the beams". The phrase becomes an exact count
// ("7 cubes") and the sentence is read again with it; objects excluded by name or colour go to
// the task's `exclude` (they stay where they stand).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "draft.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

struct Counted {
  std::string text;                  // the sentence with the count in place of the phrase
  std::vector<std::string> exclude;  // objects the sentence leaves out
  std::string question;              // when the amount is no whole number, or nothing is left
  std::vector<std::string> choices;
};

std::optional<Counted> count_exceptions(std::string_view text, const SceneIndex& index);
// "now stack the rest", "the remaining ones in a second row", "the rest on Table B": after a
// turn that took some, the objects of that kind the plan does not use yet, as an exact count
// ("5 bricks"); the text with it in place of the phrase, or nullopt.
// Objects of that kind the words leave out (another size or colour) go to `exclude`.
std::optional<Counted> rest_as_count(std::string_view text, const Context& ctx, const SceneIndex& index);
// With nothing planned: "the (whole) row of blocks" means all the blocks that stand there, and
// "respace the blocks …" puts all of them in a row again; the text said that way, or nullopt.
std::optional<std::string> standing_as_all(std::string_view text, const Context& ctx, const SceneIndex& index);
// "move everything from pallet B onto the base": "everything" on a named support is all the
// objects of the one kind that lie there; the text said that way, or nullopt.
std::optional<std::string> everything_on_support(std::string_view text, const SceneIndex& index);
// "…, not the green", "…, leave the red one where it is", "… but not the white ones": the
// sentence without that clause and the objects it leaves where they stand.
std::optional<Counted> left_alone(std::string_view text, const SceneIndex& index);
// Drops `exclude` from every task's named objects (none takes their place) and adds it to the
// task's `exclude`; when `read` said the whole group ("all the cubes"), a count of the whole
// group on the source becomes the group less those left out.
void leave_out(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex& idx,
               std::string_view read);
// Adds `exclude` to every task of the interpretation; an excluded name in its objects gives way
// to another object of its kind the program does not use yet.
void add_exclusions(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex& idx);

}  // namespace mortar::interpret::internal
