#include "all_of_them.hpp"

#include <vector>

#include "task_frame.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

std::optional<std::string> them_all_as_kind(std::string_view text, const SceneIndex& index, const Context& ctx) {
  if (!ctx.plan_tasks.empty()) return std::nullopt;
  for (const auto& t : ctx.history) {
    if (t.status == "ok") return std::nullopt;  // "them" may be what was placed
  }
  if (index.movable_types().size() != 1) return std::nullopt;
  const std::string all = "all the " + plural(index.movable_types().front());
  std::vector<std::string> toks = split_tokens(text);
  for (std::size_t i = 0; i + 1 < toks.size(); ++i) {
    const bool pron = toks[i] == "them" || toks[i] == "em" || toks[i] == "'em";
    std::size_t len = 0;
    if (pron && toks[i + 1] == "all") len = 2;  // "stack em all"
    if (toks[i] == "all" && toks[i + 1] == "of" && i + 2 < toks.size() && (toks[i + 2] == "them" || toks[i + 2] == "em"))
      len = 3;  // "stack all of them"
    if (len == 0) continue;
    std::string out;
    for (std::size_t k = 0; k < toks.size(); ++k) {
      if (k == i) out += (out.empty() ? "" : " ") + all;
      if (k >= i && k < i + len) continue;
      out += (out.empty() ? "" : " ") + toks[k];
    }
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
