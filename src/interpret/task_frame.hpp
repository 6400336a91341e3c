#pragma once
// The slots of a task sentence, filled stage by stage (task_stages.cpp) and read by one slot
// filler per operation (fill_wall.cpp, fill_grid.cpp, fill_linear.cpp, fill_stack.cpp,
// fill_place.cpp). The role pointers point into `narrowed`, so a frame is never copied.
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "analysis.hpp"
#include "sizes.hpp"

namespace mortar::interpret::internal {

struct TaskFrame {
  TaskFrame(const Analysis& analysis, std::string op_in);
  TaskFrame(const TaskFrame&) = delete;
  TaskFrame& operator=(const TaskFrame&) = delete;

  const Analysis& a;
  std::string op;
  double conf;
  std::vector<Mention> narrowed;  // the mentions, type phrases narrowed to objects
  // who is who
  const Mention* movable = nullptr;  // what to pick
  std::vector<const Mention*> named_movables;
  const Mention* src = nullptr;
  const Mention* tgt = nullptr;
  const Mention* on_top = nullptr;
  const Mention* next_to = nullptr;
  std::string side;
  Mention its_mention;  // "its left", "on top": the object placed last
  // resolved
  std::string type, source, target;
  std::vector<std::string> target_cands;
  std::vector<Length> lengths;
  std::optional<AnchorHit> anchor;
  nlohmann::json position;  // edge offsets (position.hpp), null when none
  Sizes c;
  nlohmann::json p;
  int available = 0, explicit_count = 0;
  // "which supply?", asked only once the filler shows all of them hold enough (supply_choice.hpp)
  std::optional<Interpretation> supply_question;
  std::vector<std::string> supply_cands;

  // True when one of `words` is within `window` words of the length.
  bool near_word(const Length& l, std::initializer_list<std::string_view> words, std::size_t window) const;
  // Which size a length gives: "long" or "high" (by the word right after it, "45 cm long",
  // else the nearest such word), or "" when neither is near.
  std::string dimension_of(const Length& l) const;
};

// Stages, in order; each returns the question or refusal that stops the sentence, if any.
std::optional<Interpretation> narrow_mentions(TaskFrame& f);
std::optional<Interpretation> assign_roles(TaskFrame& f);
void place_references(TaskFrame& f);
std::optional<Interpretation> resolve_source(TaskFrame& f);
std::optional<Interpretation> resolve_target(TaskFrame& f);
void read_layout_words(TaskFrame& f);

// One slot filler per operation.
Interpretation fill_wall(TaskFrame& f);
Interpretation fill_grid(TaskFrame& f);
Interpretation fill_linear(TaskFrame& f);
// "lay three studs on the table, running front to back": several long pieces said to lie one
// way are a row of them (a PLACE would drop the way they lie).
bool pieces_lie_a_way(const TaskFrame& f);
Interpretation fill_stack(TaskFrame& f);
Interpretation fill_place(TaskFrame& f);

// Shared word helpers.
bool is_int(const Word& w);
bool contains(const std::vector<std::string>& v, std::string_view s);
std::string plural(const std::string& type);
// Mentions of objects that can be picked (movable), and of supports (tables, racks).
bool is_movable(const Analysis& a, const Mention& m);
// The preposition that introduces a mention ("from", "on_top_of", "next_to", "side_left", …).
std::string prep_before(const Analysis& a, const Mention& m);
std::vector<std::string> factor_choices(int total);
std::vector<std::string> grid_choices(int total);
// The object a pronoun in a place phrase means: the one placed last in the plan, or "".
std::string antecedent(const Context& ctx, std::string_view task_op = "");
// A surface that holds objects to take and is no work table (a pallet, a cart, a bin, a rack).
bool is_supply(const SceneIndex& idx, const std::string& name);

}  // namespace mortar::interpret::internal
