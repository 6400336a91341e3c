#include "step_order.hpp"

#include <algorithm>
#include <string>

namespace mortar::interpret::internal {

namespace {

bool moves(const nlohmann::json& step, const std::string& name) {
  const auto it = step.find("objects");
  if (it == step.end() || !it->is_array()) return false;
  return std::any_of(it->begin(), it->end(), [&](const nlohmann::json& n) { return n.is_string() && n == name; });
}

// The object a step puts something on ("on_top_of"), or "".
std::string stacks_on(const nlohmann::json& step) {
  if (!step.is_object() || step.value("op", "") != "PLACE") return "";
  return step.value("on_top_of", "");
}

// The first pair (earlier, later) where the later step moves what the earlier one stacks on, and
// the later step does not itself rest on what the earlier one moved.
bool find_blocked(const nlohmann::json& prog, std::size_t& earlier, std::size_t& later) {
  for (std::size_t i = 0; i < prog.size(); ++i) {
    const std::string base = stacks_on(prog[i]);
    if (base.empty()) continue;
    for (std::size_t j = i + 1; j < prog.size(); ++j) {
      if (!prog[j].is_object() || prog[j].value("op", "") != "PLACE" || !moves(prog[j], base)) continue;
      const std::string under = stacks_on(prog[j]);
      if (!under.empty() && moves(prog[i], under)) return false;  // each needs the other first: as said
      earlier = i;
      later = j;
      return true;
    }
  }
  return false;
}

}  // namespace

void in_workable_order(nlohmann::json& prog) {
  if (!prog.is_array()) return;
  // each move brings one step forward; a bound keeps a cycle from turning for ever
  for (std::size_t round = 0; round < prog.size() * prog.size(); ++round) {
    std::size_t i = 0, j = 0;
    if (!find_blocked(prog, i, j)) return;
    nlohmann::json step = prog[j];
    prog.erase(prog.begin() + static_cast<long>(j));
    prog.insert(prog.begin() + static_cast<long>(i), std::move(step));
  }
}

}  // namespace mortar::interpret::internal
