#include "unstack.hpp"

#include "task_frame.hpp"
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

std::optional<Interpretation> remove_one_planned(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || a.has_raw("top") || a.has("layer")) return std::nullopt;
  const bool removal = a.has_raw("remove") || a.has_raw("delete") || a.has_seq("take away") ||
                       a.has_seq("get rid of") || a.has_seq("take out");
  // "remove brick 3 and put it on Table 2" says where it goes: a task, not a removal
  if (!removal || a.has("reset") || a.has_raw("everything") || a.has_raw("all") || has_place_location(a))
    return std::nullopt;
  return reject("I cannot take a single object out of the plan yet. Say \"undo\" to take back the last step, or "
                "say how the structure should change instead (for example \"make the row 3 long\").");
}

}  // namespace mortar::interpret::internal
