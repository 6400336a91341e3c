#include "task_frame.hpp"
#include "lexicon.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::interpret::internal {

using nlohmann::json;


using nlohmann::json;

bool is_int(const Word& w) { return w.is_num && w.num >= 1 && w.num == std::floor(w.num) && w.num <= 10000; }

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string plural(const std::string& type) {
  if (type.empty()) return "objects";
  const bool vowel_y = type.size() > 1 && std::string_view("aeiou").find(type[type.size() - 2]) != std::string_view::npos;
  if (type.back() == 'y' && !vowel_y) return type.substr(0, type.size() - 1) + "ies";  // "trays", "bodies"
  if (type.back() == 's' || type.back() == 'h' || type.back() == 'x') return type + "es";
  return type + "s";
}

// Mentions of objects that can be picked (movable), and of supports (tables, racks).
bool is_movable(const Analysis& a, const Mention& m) {
  if (m.kind == Mention::Kind::kPronoun) return false;
  if (!m.type.empty()) return a.index->is_movable_type(m.type);
  if (!m.names.empty()) return a.index->is_movable_type(a.index->type_of(m.names[0]));
  return false;
}

// The preposition that introduces a mention ("from", "on", "onto", "of" …) and, for
// "in the middle of X", the word before the anchor phrase.
std::string prep_before(const Analysis& a, const Mention& m) {
  std::size_t k = m.begin;
  int skipped = 0;
  while (k > 0 && skipped < 6) {
    const std::string& p = a.at(k - 1);
    if (p == "from" || p == "off" || p == "onto" || p == "on" || p == "to" || p == "into" ||
        p == "in" || p == "at" || p == "upon" || p == "over" || p == "across" || p == "along" ||
        p == "toward" || p == "beside" || p == "next" || p == "behind" || p == "of" ||
        p == "with" || p == "against" || p == "by" || p == "onto" || p == "out" ||
        p == "alongside" || p == "atop" || p == "between") {
      if (p == "of" && k >= 2 && (a.at(k - 2) == "out" || a.at(k - 2) == "off")) return "from";
      if (p == "of" && k >= 2 && a.at(k - 2) == "top") return "on_top_of";
      if (p == "to" && k >= 2 && a.at(k - 2) == "next") return "next_to";
      if (p == "to" && k >= 2 && (a.at(k - 2) == "close" || a.at(k - 2) == "adjacent")) return "next_to";
      if (p == "of" && k >= 2 && (a.at(k - 2) == "left" || a.at(k - 2) == "right" || is_compass(a.at(k - 2))) &&
          k >= 4 && a.at(k - 3) == "the" && a.at(k - 4) == "to")
        return "side_" + a.at(k - 2);
      // "on the right of the black cube", "at the left side of it": beside an object, not a place on a table
      if (p == "of" && k >= 4 && is_movable(a, m)) {
        std::size_t d = k - 2;
        if (a.at(d) == "side") --d;
        if (a.raw(d) == "hand") --d;
        const std::string& dir = a.at(d);
        if ((dir == "left" || dir == "right") && d >= 2 && a.at(d - 1) == "the" &&
            (a.at(d - 2) == "on" || a.at(d - 2) == "at" || a.at(d - 2) == "to"))
          return "side_" + dir;
      }
      if (p == "of" && k >= 2 && is_compass(a.at(k - 2)) && (k < 3 || a.at(k - 3) != "the"))
        return "side_" + a.at(k - 2);  // "north of block 5"
      if (p == "of" && k >= 2 && (a.at(k - 2) == "left" || a.at(k - 2) == "right") &&
          (k < 3 || a.at(k - 3) != "the"))
        return "side_" + a.at(k - 2);
      if (p == "of" && k >= 2 && a.at(k - 2) == "front" && k >= 3 && a.at(k - 3) == "in") return "side_backward";
      if (p == "of" && k >= 2 && a.at(k - 2) == "side") return "next_to";
      if (p == "of") {
        // "in the middle of X", "on the left side of X": the target
        return "of";
      }
      return p;
    }
    if (p == "," || p == "." || p == "and" || is_punct(p)) return "";
    ++skipped;
    --k;
  }
  return "";
}

std::vector<std::string> factor_choices(int total) {
  // Near-square walls first, a single long course last.
  std::vector<std::pair<int, int>> pairs;
  for (int l = 2; l <= total; ++l) {
    if (total % l == 0 && l <= total / l) pairs.push_back({l, total / l});
  }
  std::sort(pairs.begin(), pairs.end(), [](auto x, auto y) {
    return std::abs(x.first - x.second) < std::abs(y.first - y.second);
  });
  std::vector<std::string> out;
  for (const auto& [l, p] : pairs) {
    if (out.size() < 3) out.push_back(std::to_string(l) + " layers of " + std::to_string(p));
  }
  out.push_back("1 layer of " + std::to_string(total));
  return out;
}

std::vector<std::string> grid_choices(int total) {
  std::vector<std::string> out;
  for (int r = 1; r <= total && out.size() < 4; ++r) {
    if (total % r != 0) continue;
    const int cols = total / r;
    if (r > cols) break;
    out.push_back(std::to_string(r) + " by " + std::to_string(cols));
  }
  std::reverse(out.begin(), out.end());
  return out;
}

// The object a pronoun in a place phrase means ("on top of it", "next to them"): the one
// placed last in the plan (the top of a stack, the last of a row), or "".
std::string antecedent(const Context& ctx, std::string_view task_op) {
  for (auto it = ctx.plan_tasks.rbegin(); it != ctx.plan_tasks.rend(); ++it) {
    if (!task_op.empty() && it->op != task_op) continue;
    if (!it->objects.empty()) return it->objects.back();
    break;
  }
  for (auto t = ctx.history.rbegin(); t != ctx.history.rend(); ++t) {
    if (t->status != "ok" || !t->primitives.is_array()) continue;
    for (auto p = t->primitives.rbegin(); p != t->primitives.rend(); ++p) {
      if (!p->is_object()) continue;
      const std::string op = p->value("op", "");
      if (op == "UNDO" || op == "RESET") return "";
      if (!task_op.empty() && op != task_op) continue;
      if (op == "PLACE" && p->contains("objects") && (*p)["objects"].is_array() && !(*p)["objects"].empty())
        return (*p)["objects"].back().get<std::string>();
      if (op == "PLACE" || op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK") return "";
    }
    return "";
  }
  return "";
}


// A surface that holds objects to take and is no work table (a pallet, a cart, a bin, a rack).
bool is_supply(const SceneIndex& idx, const std::string& name) {
  const std::string t = idx.type_of(name);
  if (is_work_surface_kind(t)) return false;
  for (const auto& m : idx.movable_types()) {
    if (!idx.on_support(m, name).empty()) return true;
  }
  return false;
}

TaskFrame::TaskFrame(const Analysis& analysis, std::string op_in)
    : a(analysis), op(std::move(op_in)), conf(0.95 - 0.06 * analysis.s.corrections) {}

bool TaskFrame::near_word(const Length& l, std::initializer_list<std::string_view> words, std::size_t window) const {
  const std::size_t lo = l.begin > window ? l.begin - window : 0;
  for (std::size_t k = lo; k < l.end + window && k < a.size(); ++k) {
    for (auto wd : words) {
      if (a.at(k) == wd || a.raw(k) == wd) return true;
    }
  }
  return false;
}

std::string TaskFrame::dimension_of(const Length& l) const {
  auto next_is = [&](std::initializer_list<std::string_view> ws) {
    if (l.end >= a.size()) return false;
    for (auto wd : ws) {
      if (a.at(l.end) == wd || a.raw(l.end) == wd) return true;
    }
    return false;
  };
  // "20 cm high" after "45 cm long and": the word that follows a measure names it
  if (next_is({"long", "length", "across"})) return "long";
  if (next_is({"high", "tall", "height"})) return "high";
  if (near_word(l, {"long", "length", "across"}, 2)) return "long";
  if (near_word(l, {"high", "tall", "height"}, 2)) return "high";
  return "";
}

}  // namespace mortar::interpret::internal
