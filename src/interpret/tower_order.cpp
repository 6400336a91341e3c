#include "tower_order.hpp"

#include <string>

#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

bool tells_one_tower_in_order(const Analysis& a) {
  if (detect_task(a) != "STACK") return false;
  // several structures ("two towers", "a wall and a tower") are several steps
  if (a.has_raw("towers") || a.has_raw("stacks") || a.has_raw("piles") || a.has("wall") || a.has("grid") ||
      a.has("row"))
    return false;
  const bool level_word = a.has_raw("bottom") || a.has_raw("top") || a.has_raw("base") || a.has_seq("on it") ||
                          a.has_seq("on that") || a.has_seq("on top");
  int movables = 0;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && is_movable(a, m)) ++movables;
  }
  return level_word && movables >= 2;
}

bool uses_every_named_object(const Analysis& a, const nlohmann::json& program) {
  const std::string text = program.dump();
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kObject || !m.by_name || m.names.size() != 1 || !is_movable(a, m)) continue;
    if (text.find("\"" + m.names[0] + "\"") == std::string::npos) return false;
  }
  // A counted group ("then put ten orange ones on top") must be counted in the whole reading
  // too; else that reading dropped it, and the clauses are read one by one instead.
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.count < 2 || !is_movable(a, m)) continue;
    if (text.find("\"count\":" + std::to_string(m.count)) == std::string::npos) return false;
  }
  return true;
}

}  // namespace mortar::interpret::internal
