#include "reverse_order.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "task_frame.hpp"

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
// red"), or one PLACE of several on top of one ("red, then green, then blue on top"), after a
// PLACE of the bottom one where the tower goes: the objects bottom first, or empty.
std::vector<std::string> placed_chain(const json& prog) {
  std::vector<std::string> order;
  for (const auto& p : prog) {
    if (!p.is_object() || p.value("op", "") != "PLACE" || !p.contains("objects") || p["objects"].empty()) return {};
    if (!p.contains("on_top_of")) {
      // the tower's bottom put where the tower goes, first
      if (!order.empty() || p["objects"].size() != 1) return {};
      order.push_back(p["objects"][0].get<std::string>());
      continue;
    }
    const std::string below = p["on_top_of"].get<std::string>();
    if (order.empty()) order.push_back(below);
    else if (order.back() != below && !(order.size() == 1 && order[0] == below)) return {};
    for (const auto& o : p["objects"]) order.push_back(o.get<std::string>());
  }
  return order.size() >= 2 ? order : std::vector<std::string>{};
}

// "flip it so blue is at the bottom and red on top", "now put the red one on top instead": the
// objects of the last tower, each one named with a place in it: the chain reversed (or kept, when
// nothing asks to turn it over), the named ones moved where the words put them; empty when the
// words name anything else.
std::vector<std::string> reorder_by_marks(const Analysis& a, const std::vector<std::string>& chain) {
  const bool over = a.has_raw("flip") || a.has_raw("reverse") || a.has_raw("invert") || a.has_seq("upside down") ||
                    a.has_seq("other way");
  if (!over && !a.has_raw("instead") && !a.has_raw("now")) return {};
  std::vector<std::string> order(chain);
  if (over) std::reverse(order.begin(), order.end());
  std::string bottom, top;
  for (std::size_t i = 0; i < a.mentions.size(); ++i) {
    const Mention& m = a.mentions[i];
    if (m.kind == Mention::Kind::kPronoun) continue;
    if (m.kind == Mention::Kind::kMissing || m.names.size() != 1 || !contains(chain, m.names[0])) return {};
    std::size_t to = a.size();  // up to the next thing named ("the red one": "one" is no other)
    for (std::size_t j = i + 1; j < a.mentions.size() && to == a.size(); ++j) {
      if (a.mentions[j].kind != Mention::Kind::kPronoun) to = a.mentions[j].begin;
    }
    std::string mark;
    for (std::size_t k = m.end; k < to && k < m.end + 5; ++k) {
      const std::string& r = a.raw(k);
      if ((r == "bottom" || r == "base") && mark.empty()) mark = "bottom";
      if ((r == "top" || r == "topmost") && a.raw(k + 1) != "of" && mark.empty()) mark = "top";
    }
    if (mark.empty()) return {};
    (mark == "bottom" ? bottom : top) = m.names[0];
  }
  if (bottom.empty() && top.empty()) return {};
  if (!bottom.empty()) {
    order.erase(std::find(order.begin(), order.end(), bottom));
    order.insert(order.begin(), bottom);
  }
  if (!top.empty()) {
    order.erase(std::find(order.begin(), order.end(), top));
    order.push_back(top);
  }
  return order == chain ? std::vector<std::string>{} : order;
}

// The STACK of `order` (bottom first) after taking the last turn back: the bottom one stays
// where it stands, the others go on it.
Interpretation restack(const Analysis& a, const std::vector<std::string>& order, double conf) {
  json s = {{"op", "STACK"}, {"objects", order}, {"count", order.size()},
            {"target", a.index->scene().support_of(order.front())}};
  return program(json::array({{{"op", "UNDO"}}, s}), conf);
}

}  // namespace

std::optional<Interpretation> reverse_last_order(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  const PastTurn* t = last_program_turn(*a.ctx);
  if (!t || !t->primitives.is_array() || t->primitives.empty()) return std::nullopt;
  const double conf = 0.85 - 0.06 * a.s.corrections;
  auto chain = placed_chain(t->primitives);
  if (!chain.empty() && !says_reverse(a)) {
    if (auto order = reorder_by_marks(a, chain); !order.empty()) return restack(a, order, conf);
  }
  if (!says_reverse(a)) return std::nullopt;
  if (!chain.empty()) {
    // the new bottom one stays where it stood; the others go on it, in the reversed order
    std::reverse(chain.begin(), chain.end());
    return restack(a, chain, conf);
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
