#include "unstack.hpp"

#include "task_frame.hpp"

namespace mortar::interpret::internal {

std::optional<Interpretation> take_off_top(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty()) return std::nullopt;
  const bool off = (a.has("pick") && a.has_raw("off")) || a.has_raw("remove") || a.has_raw("unstack");
  if (!off || !a.has_raw("top")) return std::nullopt;
  const std::string top = antecedent(*a.ctx);
  if (top.empty()) return std::nullopt;
  // the table under the object as the scene has it
  const auto& scene = a.index->scene();
  std::string table;
  for (const auto& s : scene.support_chain(top)) {
    if (!a.index->is_movable_type(a.index->type_of(s))) {
      table = s;
      break;
    }
  }
  if (table.empty()) return std::nullopt;
  nlohmann::json p = {{"op", "PLACE"}, {"objects", nlohmann::json::array({top})}, {"target", table}};
  return program(nlohmann::json::array({p}), 0.75);
}

}  // namespace mortar::interpret::internal
