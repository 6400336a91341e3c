#include "tower_ref.hpp"

#include <algorithm>
#include <vector>

#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

struct Pile {
  std::string foot, top;
};

// What each object was put on (objects, the movable one below), oldest first: from the turns
// before, then from the clauses before in this turn.
std::vector<std::pair<std::vector<std::string>, std::string>> put_on(const Context& ctx, const SceneIndex& index) {
  std::vector<std::pair<std::vector<std::string>, std::string>> out;
  for (const auto& t : ctx.history) {
    if (t.status != "ok" || !t.primitives.is_array()) continue;
    for (const auto& p : t.primitives) {
      const std::string op = p.is_object() ? p.value("op", "") : "";
      if (op == "UNDO" || op == "RESET") out.clear();
      if (op != "PLACE" || !p.contains("objects") || !p["objects"].is_array()) continue;
      const std::string on = p.value("on_top_of", "");
      if (on.empty() || !index.is_movable_type(index.type_of(on))) continue;
      out.push_back({p["objects"].get<std::vector<std::string>>(), on});
    }
  }
  for (const auto& t : ctx.plan_tasks) {
    if (t.this_turn && t.op == "PLACE" && !t.objects.empty() && index.is_movable_type(index.type_of(t.target)))
      out.push_back({t.objects, t.target});
  }
  return out;
}

// The pile the plan's last task made by putting objects on a movable one, followed down to its foot.
std::optional<Pile> last_pile(const Context& ctx, const SceneIndex& index) {
  if (ctx.plan_tasks.empty() || ctx.plan_tasks.back().op != "PLACE") return std::nullopt;
  for (const auto& t : ctx.plan_tasks) {
    if (t.op == "STACK") return std::nullopt;  // a tower of its own: the words name it
  }
  const auto on = put_on(ctx, index);
  const auto& last = ctx.plan_tasks.back().objects;
  if (on.empty() || on.back().first.empty() || (!last.empty() && on.back().first.back() != last.back())) return std::nullopt;
  Pile p{on.back().second, on.back().first.back()};
  for (std::size_t guard = 0; guard < on.size(); ++guard) {
    const auto below = std::find_if(on.begin(), on.end(), [&](const auto& x) {
      return std::find(x.first.begin(), x.first.end(), p.foot) != x.first.end();
    });
    if (below == on.end()) break;
    p.foot = below->second;
  }
  return p;
}

bool one_of(const std::string& w, std::initializer_list<const char*> words) {
  return std::any_of(words.begin(), words.end(), [&](const char* x) { return w == x; });
}

}  // namespace

std::optional<std::string> tower_as_object(std::string_view text, const Context& ctx, const SceneIndex& index) {
  const auto pile = last_pile(ctx, index);
  if (!pile) return std::nullopt;
  std::vector<std::string> toks = split_tokens(text);
  for (std::size_t i = 1; i + 1 < toks.size(); ++i) {
    if (!one_of(toks[i], {"the", "that", "this"}) || !one_of(toks[i + 1], {"tower", "stack", "pile", "column"})) continue;
    if (i + 2 < toks.size() && toks[i + 2] == "of") continue;  // "the stack of bricks": new objects
    const std::string& p = toks[i - 1];
    std::string name;
    if (one_of(p, {"on", "onto", "atop"}) || (p == "of" && i >= 2 && toks[i - 2] == "top")) name = pile->top;
    if (one_of(p, {"beside", "by", "near", "behind", "alongside"}) ||
        (p == "to" && i >= 2 && toks[i - 2] == "next") ||
        (p == "of" && i >= 2 && one_of(toks[i - 2], {"left", "right", "front"})))
      name = pile->foot;
    if (name.empty()) continue;
    std::string out;
    for (std::size_t k = 0; k < toks.size(); ++k) {
      if (k == i + 1) continue;
      out += (out.empty() ? "" : " ") + (k == i ? name : toks[k]);
    }
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
