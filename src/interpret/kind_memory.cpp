#include "kind_memory.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

std::vector<std::string> kind_just_used(const Context& ctx, const SceneIndex& index,
                                        const std::vector<std::string>& cands) {
  for (auto t = ctx.plan_tasks.rbegin(); t != ctx.plan_tasks.rend(); ++t) {
    if (t->objects.empty()) continue;
    const std::string type = index.type_of(t->objects.back());
    if (std::find(cands.begin(), cands.end(), type) != cands.end()) return {type};
    break;  // the last task used another kind: nothing to go by
  }
  return cands;
}

}  // namespace mortar::interpret::internal
