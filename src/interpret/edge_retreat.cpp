#include "edge_retreat.hpp"

namespace mortar::interpret::internal {

namespace {

std::string side_word(const Analysis& a, std::size_t k) {
  const std::string& w = a.at(k);
  if (w == "left" || w == "right" || w == "front" || w == "back") return w;
  if (a.raw(k) == "rear" || a.raw(k) == "far" || a.raw(k) == "top") return "back";
  if (a.raw(k) == "near" || a.raw(k) == "bottom") return "front";
  return "";
}

// The edge the last planned task was laid at: its start, anchor or stated offset ("" if none).
std::string last_task_edge(const Context& ctx) {
  const PastTurn* t = last_program_turn(ctx);
  if (!t) return "";
  for (auto p = t->primitives.rbegin(); p != t->primitives.rend(); ++p) {
    if (!p->is_object()) continue;
    for (const char* key : {"start", "anchor"}) {
      const std::string v = p->value(key, "");
      const std::size_t u = v.find("_edge");
      if (u != std::string::npos) return v.substr(0, u);
    }
    if (p->contains("position") && (*p)["position"].is_object()) {
      for (const char* axis : {"y", "x"}) {
        const auto& pos = (*p)["position"];
        if (pos.contains(axis) && pos[axis].value("edge", "") != "center") return pos[axis].value("edge", "");
      }
    }
  }
  return "";
}

}  // namespace

std::optional<std::string> away_from_edge(const Analysis& a, std::size_t i) {
  const std::string& w = a.raw(i);
  // not "in from": "10 cm in from the back edge" is where a placement goes
  if (!(w == "back" || w == "away") || a.raw(i + 1) != "from")
    return std::nullopt;
  std::size_t k = i + 2;
  if (a.at(k) == "the" || a.raw(k) == "that" || a.raw(k) == "its") ++k;
  std::string side = side_word(a, k);
  if (!side.empty()) ++k;
  if (!(a.at(k) == "edge" || a.raw(k) == "edges" || a.raw(k) == "side")) return std::nullopt;
  if (side.empty() && a.ctx) side = last_task_edge(*a.ctx);
  if (side == "front") return "forward";
  if (side == "back") return "backward";
  if (side == "left") return "right";
  if (side == "right") return "left";
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
