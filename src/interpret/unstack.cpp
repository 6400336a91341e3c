#include "unstack.hpp"

#include "task_frame.hpp"
#include "refine_parse.hpp"
#include "task_parse.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

std::optional<Interpretation> take_off_top(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty()) return std::nullopt;
  const bool off = (a.has("pick") && a.has_raw("off")) || a.has_raw("remove") || a.has_raw("unstack");
  if (!off || !a.has_raw("top")) return std::nullopt;
  const std::string top = antecedent(*a.ctx);
  if (top.empty()) return std::nullopt;
  // the table the plan builds the tower on, else the one under the object as the scene has it
  const auto& scene = a.index->scene();
  std::string table;
  for (const auto& t : a.ctx->plan_tasks) {
    if (std::find(t.objects.begin(), t.objects.end(), top) != t.objects.end() && !t.target.empty() &&
        !a.index->is_movable_type(a.index->type_of(t.target)))
      table = t.target;
  }
  for (const auto& s : table.empty() ? scene.support_chain(top) : std::vector<std::string>{}) {
    if (!a.index->is_movable_type(a.index->type_of(s))) {
      table = s;
      break;
    }
  }
  if (table.empty()) return std::nullopt;
  nlohmann::json p = {{"op", "PLACE"}, {"objects", nlohmann::json::array({top})}, {"target", table}};
  return program(nlohmann::json::array({p}), 0.75);
}

std::optional<Interpretation> take_back_last(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || has_place_location(a)) return std::nullopt;
  const bool take = a.has("pick") || a.has_raw("take") || a.has_raw("lift");
  const bool back = take && (a.has_raw("off") || a.has_raw("away") || a.has_raw("back") || a.has_raw("out"));
  if (!back && !a.has_raw("remove")) return std::nullopt;
  // the objects named, each by itself ("block 1", "the red block"), must be the last task's
  std::vector<std::string> named;
  for (const auto& m : a.mentions) {
    // "block 1", "the yellow one": one object each (a plain "it" says nothing of which)
    const bool one = m.kind == Mention::Kind::kObject || (m.kind == Mention::Kind::kPronoun && a.at(m.head) == "one");
    if (!one || m.names.size() != 1 || !a.index->is_movable_type(a.index->type_of(m.names[0]))) continue;
    named.push_back(m.names[0]);
  }
  const auto& last = a.ctx->plan_tasks.back().objects;
  if (named.empty() || last.empty()) return std::nullopt;
  // "take the red block off the blue one": the object it comes off is named too
  for (const auto& n : last) {
    if (std::find(named.begin(), named.end(), n) == named.end()) return std::nullopt;
  }
  // any other object named is what they come off; one an earlier step placed would go too
  for (const auto& n : named) {
    if (std::find(last.begin(), last.end(), n) != last.end()) continue;
    for (std::size_t t = 0; t + 1 < a.ctx->plan_tasks.size(); ++t) {
      const auto& o = a.ctx->plan_tasks[t].objects;
      if (std::find(o.begin(), o.end(), n) != o.end()) return std::nullopt;
    }
  }
  return program(nlohmann::json::array({{{"op", "UNDO"}}}), 0.8);
}

std::optional<Interpretation> remove_one_planned(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || a.has_raw("top") || a.has("layer")) return std::nullopt;
  const bool removal = a.has_raw("remove") || a.has_raw("delete") || a.has_seq("take away") ||
                       a.has_seq("get rid of") || a.has_seq("take out");
  // "remove brick 3 and put it on Table 2" says where it goes: a task, not a removal
  if (!removal || a.has("reset") || a.has_raw("everything") || a.has_raw("all") || has_place_location(a))
    return std::nullopt;
  return refuse("I cannot take a single object out of the plan yet. Say \"undo\" to take back the last step, or "
                "say how the structure should change instead (for example \"make the row 3 long\").");
}

std::optional<Interpretation> extreme_of_planned(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || detect_refinement(a).empty()) return std::nullopt;
  static const char* const kExtremes[] = {"leftmost", "rightmost", "frontmost", "foremost", "backmost",
                                          "rearmost", "hindmost", "topmost", "uppermost", "end"};
  bool extreme = a.has_seq("far left") || a.has_seq("far right") || a.has_seq("on the end");
  for (std::size_t i = 0; i < a.size() && !extreme; ++i) {
    for (const char* w : kExtremes) extreme = extreme || a.raw(i) == w;
  }
  if (!extreme || a.has_raw("all") || a.has_raw("everything")) return std::nullopt;
  const std::vector<std::string>& planned = a.ctx->plan_tasks.back().objects;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && m.by_name) return std::nullopt;  // "brick_3" says which
    // "…, then two noggins at the right end": objects of a kind not planned are new ones
    if (m.kind == Mention::Kind::kType && m.count > 0 && a.index->is_movable_type(m.type) &&
        std::none_of(m.names.begin(), m.names.end(),
                     [&](const std::string& n) { return std::find(planned.begin(), planned.end(), n) != planned.end(); }))
      return std::nullopt;
  }
  if (planned.size() < 2) return std::nullopt;
  return clarify("Which one do you mean? I cannot tell which of the planned ones that is from the words: name it, "
                 "for example " + planned.front() + " or " + planned.back() + ".",
                 planned);
}

}  // namespace mortar::interpret::internal
