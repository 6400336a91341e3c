#include "fill_query.hpp"

#include "structures.hpp"
#include "task_frame.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// "could you …", "can you please …", "would you …": a request, not a question.
bool polite_request(const Analysis& a) {
  if (a.size() < 2) return false;
  const std::string& r0 = a.raw(0);
  return (r0 == "could" || r0 == "can" || r0 == "would" || r0 == "will") && (a.raw(1) == "you" || a.raw(1) == "u");
}

bool is_question(const Analysis& a) {
  if (a.size() == 0 || polite_request(a)) return false;
  const std::string& r0 = a.raw(0);
  static const char* const kStarts[] = {"how", "what", "which", "is", "are", "will", "would", "does", "do",
                                        "can", "could", "where", "whats", "hows", "whereabouts"};
  for (const char* s : kStarts) {
    if (r0 == s) return true;
  }
  return a.raw(a.size() - 1) == "?";
}

// What the question is about: a named object, a planned structure, a kind of object.
std::optional<json> about(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && m.by_name && m.names.size() == 1 && is_movable(a, m)) return json(m.names[0]);
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string task = w == "wall" ? "WALL" : w == "grid" ? "GRID" : w == "row" || w == "line" ? "LINEAR"
                             : w == "stack" || a.raw(i) == "tower" ? "STACK" : "";
    if (task.empty() || a.in_mention[i]) continue;
    bool planned = false;
    for (const auto& t : a.ctx->plan_tasks) planned = planned || t.op == task;
    if (planned) return json{{"by", "task"}, {"task", task}};
    // "is there room for another course on the wall?": the one that stands
    for (const auto& s : standing_structures(*a.index)) {
      const bool same = (task == "WALL" && s.kind != StandingStructure::Kind::kTower) ||
                        (task == "STACK" && s.kind == StandingStructure::Kind::kTower) ||
                        (task == "LINEAR" && s.kind == StandingStructure::Kind::kRow);
      if (same) return json(s.objects.front());
    }
    return json{{"by", "task"}, {"task", task}};
  }
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kType && is_movable(a, m)) return json{{"by", "type"}, {"type", m.type}};
  }
  for (const auto& m : a.mentions) {  // "can the robot reach the high table?"
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1) return json(m.names[0]);
  }
  return std::nullopt;
}

std::string ask_of(const Analysis& a) {
  const bool left = a.has_raw("left") || a.has_raw("remaining") || a.has_raw("still") || a.has_raw("spare") ||
                    a.has_seq("not used") || a.has_raw("unused");
  if (a.has_seq("room for") || a.has_seq("space for") || a.has_seq("enough room") || a.has_seq("enough space"))
    return "room_for_more";
  if (a.has_raw("reach") || a.has_raw("reachable")) return "reach";
  if (a.has_raw("fit") || a.has_raw("fits")) return "fits";
  if (a.has_seq("how tall") || a.has_seq("how high") || a.has_raw("height") || a.has_seq("what height")) return "height";
  if (a.raw(0) == "which" || a.has_seq("which ones")) return "which";
  if (a.has_seq("how many") || a.has_seq("how much") || a.has_seq("number of")) return left ? "remaining" : "count";
  return "";
}

}  // namespace

std::optional<Interpretation> read_query(const Analysis& a) {
  if (!a.ctx || !is_question(a)) return std::nullopt;
  const std::string ask = ask_of(a);
  if (ask.empty()) return std::nullopt;
  json q = {{"op", "QUERY"}, {"ask", ask}};
  if (auto ab = about(a)) q["about"] = *ab;
  if (ask == "room_for_more") {
    // "room for another course", "space for two more"
    int n = 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.w()[i].is_num && a.w()[i].num >= 1 && a.w()[i].num <= 200) n = static_cast<int>(a.w()[i].num);
    }
    q[a.has("layer") ? "layers" : "count"] = n;
  }
  return program(json::array({q}), 0.85 - 0.06 * a.s.corrections);
}

}  // namespace mortar::interpret::internal
