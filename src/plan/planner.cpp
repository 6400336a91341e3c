#include "mortar/core/words.hpp"
#include "mortar/plan/planner.hpp"

#include "refine.hpp"
#include "tasks.hpp"

namespace mortar::plan {

namespace {

// The layout without the tasks that took objects from `source` (and their placements).
Layout without_tasks_from(const Layout& layout, const std::string& source, std::vector<std::string>& removed) {
  Layout out;
  std::vector<int> new_index(layout.tasks.size(), -1);
  for (std::size_t t = 0; t < layout.tasks.size(); ++t) {
    if (layout.tasks[t].source == source) {
      removed.push_back(layout.tasks[t].summary);
      continue;
    }
    new_index[t] = static_cast<int>(out.tasks.size());
    out.tasks.push_back(layout.tasks[t]);
  }
  for (const auto& p : layout.placements) {
    const int t = new_index[static_cast<std::size_t>(p.task)];
    if (t < 0) continue;
    Placement q = p;
    q.task = t;
    out.placements.push_back(q);
  }
  return out;
}

// A task that finds its source used up by earlier tasks from the same source is the user
// saying what to build instead: it replaces them.
template <typename Task>
Expected<Applied> expand_or_replace(const Layout& layout, const Task& task, const scene::Scene& scene) {
  auto first = internal::expand(layout, task, scene);
  if (first || task.source.empty() || first.error().subject() != task.source) return first;
  std::vector<std::string> removed;
  const Layout rest = without_tasks_from(layout, task.source, removed);
  if (removed.empty()) return first;
  auto second = internal::expand(rest, task, scene);
  if (!second) return first;
  second->message += ", in place of " + and_list(removed);
  return second;
}

}  // namespace

Expected<Applied> apply_primitive(const Layout& layout, const primitives::Primitive& p,
                                  const scene::Scene& scene) {
  return std::visit(
      [&](const auto& prim) -> Expected<Applied> {
        using T = std::decay_t<decltype(prim)>;
        if constexpr (std::is_same_v<T, primitives::Undo> || std::is_same_v<T, primitives::Reset>) {
          return Error(ErrorCode::kInternal, "UNDO and RESET act on the session, not on a layout.");
        } else if constexpr (std::is_same_v<T, primitives::Query>) {
          return Error(ErrorCode::kInternal, "A question is answered by the session, not planned.");
        } else if constexpr (std::is_same_v<T, primitives::Continue>) {
          return internal::expand(layout, prim, scene);
        } else if constexpr (std::is_same_v<T, primitives::Move> || std::is_same_v<T, primitives::Rotate> ||
                             std::is_same_v<T, primitives::Align>) {
          return internal::refine(layout, prim, scene);
        } else {
          return expand_or_replace(layout, prim, scene);
        }
      },
      p);
}

}  // namespace mortar::plan
