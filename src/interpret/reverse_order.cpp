#include "reverse_order.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// The words ask for the order reversed, and name nothing else ("flip it so blue is at the
// bottom" names what goes where: that is an ordered stack of its own).
bool says_reverse(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun) return false;
  }
  if (a.has_seq("other way round") || a.has_seq("other way around") || a.has_seq("reverse order") ||
      a.has_seq("in reverse") || a.has_seq("opposite order") || a.has_seq("upside down"))
    return true;
  const bool verb = a.has_raw("reverse") || a.has_raw("flip") || a.has_raw("invert") || a.has_raw("swap");
  const bool what = a.has_raw("it") || a.has_raw("order") || a.has_raw("stack") || a.has_raw("tower") ||
                    a.has_raw("row") || a.has_raw("line") || a.has_raw("them") || a.has_raw("sequence");
  return verb && what && a.size() <= 6;
}

// A chain of PLACEs each on the one placed before ("the red on the blue, then the green on the
// red"): the objects bottom first, or empty.
std::vector<std::string> placed_chain(const json& prog) {
  std::vector<std::string> order;
  for (const auto& p : prog) {
    if (!p.is_object() || p.value("op", "") != "PLACE" || !p.contains("objects") || p["objects"].size() != 1 ||
        !p.contains("on_top_of"))
      return {};
    const std::string below = p["on_top_of"].get<std::string>();
    if (order.empty()) order.push_back(below);
    else if (order.back() != below) return {};
    order.push_back(p["objects"][0].get<std::string>());
  }
  return order.size() >= 2 ? order : std::vector<std::string>{};
}

}  // namespace

std::optional<Interpretation> reverse_last_order(const Analysis& a) {
  if (!a.ctx || !says_reverse(a)) return std::nullopt;
  const PastTurn* t = last_program_turn(*a.ctx);
  if (!t || !t->primitives.is_array() || t->primitives.empty()) return std::nullopt;
  const double conf = 0.85 - 0.06 * a.s.corrections;
  if (auto chain = placed_chain(t->primitives); !chain.empty()) {
    std::reverse(chain.begin(), chain.end());
    // the new bottom one stays where it stood; the others go on it, in the reversed order
    json s = {{"op", "STACK"}, {"objects", chain}, {"count", chain.size()},
              {"target", a.index->scene().support_of(chain.front())}};
    return program(json::array({{{"op", "UNDO"}}, s}), conf);
  }
  if (t->primitives.size() != 1 || a.ctx->plan_tasks.empty()) return std::nullopt;
  json task = t->primitives[0];
  const std::string op = task.value("op", "");
  const auto& placed = a.ctx->plan_tasks.back();
  if ((op != "STACK" && op != "LINEAR") || placed.op != op || placed.objects.size() < 2) return std::nullopt;
  std::vector<std::string> objs(placed.objects.rbegin(), placed.objects.rend());
  task["objects"] = objs;
  task["count"] = objs.size();
  task.erase("bottom");
  task.erase("top");
  return program(json::array({{{"op", "UNDO"}}, task}), conf);
}

}  // namespace mortar::interpret::internal
