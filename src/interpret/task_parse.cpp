#include "task_parse.hpp"

#include "sizes.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

bool is_int(const Word& w) { return w.is_num && w.num >= 1 && w.num == std::floor(w.num) && w.num <= 10000; }

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string plural(const std::string& type) {
  if (type.empty()) return "objects";
  if (type.back() == 'y') return type.substr(0, type.size() - 1) + "ies";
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
std::string antecedent(const Context& ctx, std::string_view task_op = "") {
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

}  // namespace

bool pronoun_in_place_role(const Analysis& a, const Mention& m) {
  const std::string prep = prep_before(a, m);
  return prep == "on_top_of" || prep == "next_to" || prep.rfind("side_", 0) == 0 || prep == "beside" ||
         prep == "behind" || prep == "atop" || prep == "alongside" || prep == "on" || prep == "onto" ||
         prep == "upon";
}

void resolve_place_pronouns(Analysis& a) {
  if (!a.ctx) return;
  const auto& idx = *a.index;
  bool changed = false;
  bool other_movable = false;
  for (auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) {
      const std::string prep = prep_before(a, m);
      const bool place = prep == "on_top_of" || prep == "next_to" || prep.rfind("side_", 0) == 0 ||
                         prep == "beside" || prep == "behind" || prep == "atop" || prep == "alongside" ||
                         ((prep == "on" || prep == "onto" || prep == "upon") && other_movable);
      if (!place || (a.raw(m.head) != "it" && a.raw(m.head) != "them" && a.raw(m.head) != "that")) continue;
      const std::string n = antecedent(*a.ctx);
      if (n.empty()) continue;
      m.kind = Mention::Kind::kObject;
      m.names = {n};
      m.by_name = true;
      m.type = "";
      changed = true;
      continue;
    }
    const std::string t = !m.type.empty() ? m.type : idx.type_of(m.names.empty() ? "" : m.names[0]);
    if (idx.is_movable_type(t)) other_movable = true;
  }
  // "on top of the wall", "next to the stack": the planned task's last object
  for (std::size_t i = 2; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string& r = a.raw(i);
    std::string op = w == "wall" ? "WALL" : (r == "tower" || r == "pile" || (w == "stack" && !a.in_mention[i])) ? "STACK"
                   : w == "row" || w == "line" ? "LINEAR" : "";
    if (op.empty() || a.in_mention[i]) continue;
    if (!(a.at(i - 1) == "the" || a.at(i - 1) == "that" || a.at(i - 1) == "this")) continue;
    const bool on_top = a.at(i - 2) == "of" && i >= 3 && a.at(i - 3) == "top";
    const bool on = a.at(i - 2) == "on" || a.at(i - 2) == "onto" || a.at(i - 2) == "atop";
    if (!on_top && !on) continue;
    const std::string n = antecedent(*a.ctx, op);
    if (n.empty()) continue;
    Mention m;
    m.kind = Mention::Kind::kObject;
    m.names = {n};
    m.by_name = true;
    m.begin = i - 1;
    m.head = i;
    m.end = i + 1;
    m.definite = true;
    a.mentions.push_back(m);
    a.in_mention[i] = true;
    changed = true;
  }
  if (changed) {
    std::sort(a.mentions.begin(), a.mentions.end(), [](const Mention& x, const Mention& y) { return x.begin < y.begin; });
  }
}

bool has_place_location(const Analysis& a) {
  for (std::size_t k = 1; k + 1 < a.size(); ++k) {  // "to its left", "on its right side"
    const std::string& d = a.at(k + 1);
    if (a.raw(k) == "its" && (a.at(k - 1) == "to" || a.at(k - 1) == "on" || a.at(k - 1) == "at") &&
        (d == "left" || d == "right" || d == "front" || d == "back" || d == "side"))
      return true;
  }
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    const std::string prep = prep_before(a, m);
    if (m.begin > 0 && (a.at(m.begin - 1) == "toward" || a.at(m.begin - 1) == "closer")) continue;
    if (prep == "on_top_of" || prep == "next_to" || prep.rfind("side_", 0) == 0 || prep == "beside" ||
        prep == "onto" || prep == "into" || prep == "upon" || prep == "atop" || prep == "behind" ||
        prep == "alongside")
      return true;
    if ((prep == "on" || prep == "to" || prep == "in" || prep == "at" || prep == "of") &&
        !is_movable(a, m))
      return true;
    if (prep == "on" && m.kind == Mention::Kind::kObject && m.by_name) return true;
    if (is_movable(a, m) && a.at(m.end) == "on" && a.at(m.end + 1) == "top" && a.at(m.end + 2) != "of" &&
        !antecedent(*a.ctx).empty())
      return true;  // "a brick on top"
    if ((prep == "on" || prep == "onto") && m.kind == Mention::Kind::kType && m.names.size() == 1 && !m.plural)
      return true;  // "on the yellow block"
  }
  return false;
}

// A counted mention that sizes or re-counts the planned structure rather than naming new
// objects: "make it 4 bricks long", "taller by two bricks", "make it 5 beams".
static bool count_is_change(const Analysis& a, const Mention& m, int* delta = nullptr) {
  const std::string& after = a.raw(m.end);
  if (after == "long" || after == "high" || after == "tall" || after == "wide" || after == "deep") return true;
  if (m.count < 1) return false;
  if (prep_before(a, m) == "by" && m.begin >= 2) {
    bool bigger = false, smaller = false;
    for (std::size_t k = 0; k < m.begin; ++k) {
      const std::string& r = a.raw(k);
      bigger = bigger || r == "taller" || r == "higher" || r == "longer" || r == "wider" || r == "bigger";
      smaller = smaller || r == "shorter" || r == "lower" || r == "smaller" || r == "narrower";
    }
    if (bigger || smaller) {
      if (delta) *delta = bigger ? m.count : -m.count;
      return true;
    }
  }
  return m.begin >= 2 && a.at(m.begin - 2) == "build" &&
         (a.raw(m.begin - 1) == "it" || a.raw(m.begin - 1) == "them" || a.raw(m.begin - 1) == "that") &&
         !has_place_location(a);
}

bool is_creation(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) == "pick") return true;
    if (a.at(i) != "build") continue;
    std::size_t j = i + 1;
    while (j < a.size() && (a.at(j) == "me" || a.at(j) == "us" || a.at(j) == "please")) ++j;
    const std::string& n = a.at(j);
    if (n != "the" && n != "it" && n != "them" && n != "everything" && n != "that" && n != "this") return true;
  }
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    const std::string prep = prep_before(a, m);
    if ((prep == "from" || prep == "off" || prep == "out") && !is_movable(a, m)) return true;
    const std::string& after = a.raw(m.end);
    const bool comparative = after == "taller" || after == "higher" || after == "longer" || after == "wider" ||
                             after == "shorter" || after == "more" || after == "fewer" || after == "less";
    if (is_movable(a, m) && m.count > 0 && !comparative && !(a.ctx && !a.ctx->plan_tasks.empty() &&
                                                              count_is_change(a, m)))
      return true;
  }
  for (std::size_t i = 0; i + 2 < a.size(); ++i) {
    const std::string& t = a.at(i + 2);
    const bool task_noun = t == "wall" || t == "grid" || t == "line" || t == "row" || t == "stack";
    if (task_noun && (a.at(i + 1) == "a" || a.at(i + 1) == "an") &&
        (a.at(i) == "as" || a.at(i) == "into" || a.at(i) == "in" || a.at(i) == "make")) return true;
  }
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (a.in_mention[i]) continue;
    if (is_int(a.w()[i]) && (a.at(i + 1) == "layer" || a.at(i + 1) == "row" || a.at(i + 1) == "column" ||
                             a.at(i + 1) == "x" || a.at(i + 1) == "by"))
      return true;
  }
  return false;
}

std::string detect_task(const Analysis& a) {
  auto stack_word_free = [&]() {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.at(i) == "stack" && !a.in_mention[i]) return true;
    }
    return false;
  };
  auto free_word = [&](std::string_view canon) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if ((a.at(i) == canon || a.raw(i) == canon) && !a.in_mention[i]) return true;
    }
    return false;
  };
  if (free_word("wall") || a.has("bond") || a.has_seq("brick wall")) return "WALL";
  if (a.has("grid")) return "GRID";
  for (std::size_t i = 0; i + 2 < a.size(); ++i) {
    if (a.in_mention[i] || a.at(i + 3) == "deg" || unit_metres(a.at(i + 3))) continue;
    if (is_int(a.w()[i]) && (a.at(i + 1) == "x" || a.at(i + 1) == "by") && is_int(a.w()[i + 2]))
      return "GRID";
  }
  if (a.has("row") && a.has("column")) return "GRID";
  for (std::size_t i = 1; i < a.size(); ++i) {  // "in 3 columns", "two rows" of a grid
    if (a.raw(i) == "columns" && is_int(a.w()[i - 1]) && a.w()[i - 1].num > 1) return "GRID";
  }
  if (a.has("layer")) return "WALL";
  // rows: "3 rows of 3" is a grid; "in a row" / "one row" a line
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) != "row") continue;
    if (a.raw(i) == "rows" && i > 0 && is_int(a.w()[i - 1]) && a.w()[i - 1].num > 1) return "GRID";
  }
  if (free_word("line") || free_word("row") || a.has_seq("side by side") || a.has_raw("linear") ||
      a.has_raw("lined") || a.has_raw("lining") || a.has_seq("end to end") ||
      a.has("apart") || (a.has("even") && a.has("spaced")) || a.has_seq("in a line") ||
      a.has_seq("next to each other") || a.has_seq("next to one another") || a.has_seq("one next to the other") ||
      a.has_seq("one next to another") || a.has_seq("beside each other") || a.has_seq("beside one another") ||
      a.has_seq("one after the other") || a.has_seq("one after another") || a.has_seq("alongside each other"))
    return "LINEAR";
  if (stack_word_free() || free_word("tower") || free_word("pile") || a.has_raw("heap") ||
      a.has_seq("on top of each other") || a.has_seq("on top of one another") ||
      a.has_seq("one on top of another") || a.has_seq("one on top of the other"))
    return "STACK";
  if (a.has("column") && !a.has("row")) return "STACK";
  if (a.has("even") || a.has("spaced")) return "LINEAR";
  if ((a.has("put") || a.has("move")) && (a.has_seq("front to back") || a.has_seq("back to front") ||
                                          a.has_seq("left to right") || a.has_seq("right to left")))
    return "LINEAR";  // "put three beams on the table running front to back"
  if (a.has("put") || a.has("pick") || a.has("build") || a.has("move") || a.has_raw("stick") ||
      a.has_raw("drop"))
    return "PLACE";
  return "";
}

namespace {

// The last task primitive of kind `op` in the conversation that is still planned, or nullptr.
const json* previous_task(const Analysis& a, const std::string& op, std::size_t* turn = nullptr) {
  bool planned = false;
  for (const auto& t : a.ctx->plan_tasks) planned = planned || t.op == op;
  if (!planned) return nullptr;
  for (std::size_t k = a.ctx->history.size(); k-- > 0;) {
    const PastTurn& t = a.ctx->history[k];
    if (t.status != "ok" || !t.primitives.is_array()) continue;
    for (auto p = t.primitives.rbegin(); p != t.primitives.rend(); ++p) {
      if (!p->is_object()) continue;
      const std::string o = p->value("op", "");
      if (o == "RESET" || o == "UNDO") return nullptr;
      if (o == op) {
        if (turn) *turn = k;
        return &*p;
      }
    }
  }
  return nullptr;
}

// The program that puts `changed` in place of the task planned at history[turn]: go back to
// before that turn, plan the changed task, and make the later changes again.
json replace_task(const Analysis& a, std::size_t turn, const json& changed, const json* original = nullptr) {
  const auto& h = a.ctx->history;
  const json& orig = h[turn].primitives;
  json later = json::array();
  int steps = 1;
  for (std::size_t k = turn + 1; k < h.size(); ++k) {
    if (h[k].status != "ok" || !h[k].primitives.is_array()) continue;
    ++steps;
    for (const auto& p : h[k].primitives) later.push_back(p);
  }
  json prog = json::array({{{"op", "UNDO"}, {"steps", steps}}});
  for (const auto& p : orig) {
    // the turn's other primitives stay; the changed task takes the old one's place
    if (original ? p == *original
                 : p.value("op", "") == changed.value("op", "") && p.value("target", "") == changed.value("target", "") &&
                       p.value("source", "") == changed.value("source", ""))
      prog.push_back(changed);
    else
      prog.push_back(p);
  }
  for (const auto& p : later) prog.push_back(p);
  if (steps == 1) prog[0].erase("steps");
  if (prog.size() > 8) return json::array({changed});
  return prog;
}

// "make it 3 layers instead", "add another layer", "make the stack 5 high", "make the grid
// 3 by 3": the planned task again with the counts changed. Nothing new to pick is named.
std::optional<Interpretation> change_previous_task(const Analysis& a, const std::string& op, const Sizes& c) {
  std::size_t turn = 0;
  const json* prev = previous_task(a, op, &turn);
  if (!prev) return std::nullopt;
  // "one more time", "once more": a repeat of the last change, not a bigger structure
  if (a.has_seq("more time") || a.has_seq("once more") || a.has_seq("more times")) return std::nullopt;
  bool pronoun = false, own = false;
  int delta = 0;  // "two bricks taller", "3 more"
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun && (a.raw(m.head) == "it" || a.raw(m.head) == "them")) pronoun = true;
    if (m.kind == Mention::Kind::kPronoun) continue;
    if (a.at(m.end) == "per" || a.at(m.end) == "each") continue;
    const std::string& after = a.raw(m.end);
    if (after == "taller" || after == "higher" || after == "longer" || after == "wider" || after == "more") {
      delta = std::max(1, m.count);
      continue;
    }
    if (after == "shorter" || after == "fewer" || after == "less") {
      delta = -std::max(1, m.count);
      continue;
    }
    if (int d = 0; count_is_change(a, m, &d)) {
      if (d) delta = d;
      continue;
    }
    const std::string prep = prep_before(a, m);
    if (is_movable(a, m) && (m.count > 1 || m.by_name)) own = true;
    if (!is_movable(a, m) && (prep == "from" || prep == "off" || prep == "out")) own = true;
  }
  const std::string noun = op == "WALL" ? "wall" : op == "GRID" ? "grid" : op == "STACK" ? "stack" : "row";
  bool determined = false;
  for (std::size_t i = 1; i < a.size(); ++i) {
    const bool noun_here = a.at(i) == noun || (op == "STACK" && (a.raw(i) == "tower" || a.raw(i) == "pile")) ||
                           (op == "LINEAR" && a.at(i) == "line");
    if (noun_here && (a.at(i - 1) == "the" || a.at(i - 1) == "that" || a.at(i - 1) == "this")) determined = true;
  }
  const bool more = a.has_seq("another layer") || a.has_seq("more layer") || a.has_seq("extra layer") ||
                    a.has_seq("additional layer") || a.has_seq("another row") || a.has_seq("extra row") ||
                    a.has_seq("one more") || a.has_seq("another one");
  const bool fewer = a.has_seq("fewer layer") || a.has_seq("less layer") || a.has_seq("remove a layer") ||
                     a.has_seq("remove the top layer") || a.has_seq("take off a layer") || a.has_seq("one fewer") ||
                     a.has_seq("one less");
  const bool taller = a.has_raw("taller") || a.has_raw("higher") || a.has_raw("longer") || a.has_raw("wider") ||
                      a.has_raw("bigger") || a.has_raw("shorter") || a.has_raw("lower") || a.has_raw("smaller");
  // "20 cm apart", "space them 30 cm apart", "with 5 cm gaps instead"
  bool spacing = false, gap = false;
  double spacing_m = 0.0;
  for (const auto& l : find_lengths(a.w())) {
    for (std::size_t k = l.begin > 3 ? l.begin - 3 : 0; k < l.end + 3 && k < a.size(); ++k) {
      if (a.at(k) == "apart" || a.at(k) == "spaced" || a.at(k) == "gap") {
        spacing = true;
        spacing_m = l.metres;
        gap = gap || a.at(k) == "gap";
      }
    }
  }
  if (op != "LINEAR" && op != "GRID") spacing = false;
  bool source_named = false;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && !is_movable(a, m) && prep_before(a, m) == "from") source_named = true;
  }
  for (std::size_t i = 0; i + 1 < a.size() && !delta; ++i) {  // "two more", "3 extra"
    if (a.w()[i].is_num && a.w()[i].num >= 1 && !a.in_mention[i] &&
        (a.at(i + 1) == "more" || a.raw(i + 1) == "extra" || a.raw(i + 1) == "additional"))
      delta = static_cast<int>(a.w()[i].num);
  }
  const bool bond_word = op == "WALL" && (a.has("running") || a.has_raw("staggered") || a.has_seq("stack bond"));
  // "put it in the front right corner", "move the stack to the left side": a corner or half of
  // the same table, which an alignment cannot say
  std::string new_anchor;
  if (op != "LINEAR" && (pronoun || determined) && (a.has("put") || a.has("move"))) {
    if (const auto an = find_anchor(a);
        an && (an->anchor.find("corner") != std::string::npos || an->anchor.find("_side") != std::string::npos)) {
      bool other_place = false;
      for (const auto& m : a.mentions) {
        if (m.kind == Mention::Kind::kPronoun || is_movable(a, m)) continue;
        if (m.names.size() != 1 || m.names[0] != prev->value("target", "")) other_place = true;
      }
      if (!other_place && find_lengths(a.w()).empty()) new_anchor = an->anchor;
    }
  }
  bool place_named = false;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && m.kind != Mention::Kind::kMissing && !is_movable(a, m) &&
        m.names.size() == 1 && m.names[0] != prev->value("target", ""))
      place_named = true;
  }
  if (own || source_named || !(pronoun || determined || a.has_raw("instead") || more || fewer || spacing || delta ||
                               bond_word || !new_anchor.empty() || place_named))
    return std::nullopt;
  json p = *prev;
  bool changed = false;
  if (!new_anchor.empty() && p.value("anchor", "") != new_anchor) {
    p["anchor"] = new_anchor;
    changed = true;
  }
  // "actually put them on the pallet instead", "move the wall onto Table 3": the same structure
  // on another support
  if ((pronoun || determined) && (a.has("put") || a.has("move"))) {
    std::vector<std::string> places;
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing || is_movable(a, m)) continue;
      const std::string prep = prep_before(a, m);
      if (m.names.size() == 1 && (prep == "on" || prep == "onto" || prep == "to" || prep == "into"))
        places.push_back(m.names[0]);
    }
    if (places.size() == 1 && places[0] != p.value("target", "") && places[0] != p.value("source", "")) {
      p["target"] = places[0];
      changed = true;
    }
  }
  if (spacing && op == "LINEAR") {
    double s = spacing_m;
    if (gap) {  // a gap between neighbours: add the width of an object across the row
      const std::string type = p.value("object_type", "");
      const auto names = a.index->of_type(type);
      if (!names.empty()) {
        const auto* o = a.index->scene().find(names[0]);
        const bool perpendicular = p.value("orientation", "") == "perpendicular";
        s += perpendicular ? std::max(o->size.x(), o->size.y()) : std::min(o->size.x(), o->size.y());
      }
    }
    if (s < 0.01 || s > 2.0) return std::nullopt;
    p["spacing"] = "fixed";
    p["spacing_m"] = s;
    changed = true;
  } else if (spacing && op == "GRID") {
    if (spacing_m > 0.5) return std::nullopt;
    p["gap_m"] = spacing_m;
    changed = true;
  }
  auto set_int = [&](const char* key, int v) {
    if (v >= 1) {
      p[key] = v;
      changed = true;
    }
  };
  if (op == "WALL") {
    const int layers = p.value("layers", 1), per = p.value("per_layer", 1);
    int nl = c.layers ? c.layers : c.high;
    int np = c.per_layer;
    if (c.cross_a && !nl && !np) np = c.cross_a, nl = c.cross_b;
    if (!nl && !np && c.total && a.has("layer")) nl = c.total;
    if (more && !nl && !np && !a.has_seq("per layer") && !a.has_seq("each layer")) nl = layers + 1;
    if (more && !nl && !np) np = per + 1;
    if (fewer && !nl && !np) nl = layers - 1;
    if (!nl && !np && c.total && !delta && c.total % std::max(1, layers) == 0) np = c.total / std::max(1, layers);
    if (delta && !nl && !np) {  // "two bricks taller" adds layers, "longer" adds per layer
      if (a.has_raw("longer") || a.has_raw("wider") || a.has_raw("shorter")) np = per + delta;
      else nl = layers + delta;
    }
    set_int("layers", nl);
    set_int("per_layer", np);
    if (a.has("running") || a.has_raw("staggered")) p["bond"] = "running", changed = true;
    else if (a.has_seq("stack bond")) p["bond"] = "stack", changed = true;
  } else if (op == "GRID") {
    int r = c.rows, k = c.columns;
    if (c.cross_a) r = c.cross_a, k = c.cross_b;
    if (more && !r && !k) r = p.value("rows", 1) + 1;
    set_int("rows", r);
    set_int("columns", k);
  } else {  // STACK, LINEAR
    int n = c.total ? c.total : c.high;
    const int cur = p.value("count", 1);
    if (delta) n = cur + delta;
    else if (more && a.has_seq("one more")) n = cur + 1;
    else if (more && c.total) n = cur + c.total;
    else if (more) n = cur + 1;
    if (fewer && !delta) n = cur - 1;
    if (taller && !n && !more) return std::nullopt;
    set_int("count", n);
  }
  if (!changed) return std::nullopt;
  return program(replace_task(a, turn, p, prev), 0.85 - 0.06 * a.s.corrections);
}

}  // namespace

std::optional<Interpretation> parse_task_change(const Analysis& a, const std::string& op) {
  if (op == "PLACE" || op.empty()) return std::nullopt;
  return change_previous_task(a, op, read_sizes(a, op, find_lengths(a.w())));
}

Interpretation parse_task(const Analysis& a, const std::string& op_in) {
  std::string op = op_in;
  if (op != "PLACE") {
    const Sizes c0 = read_sizes(a, op, find_lengths(a.w()));
    if (auto r = change_previous_task(a, op, c0)) return *r;
  }
  const auto& idx = *a.index;
  const Answer& ans = a.answer;
  double conf = 0.95 - 0.06 * a.s.corrections;
  std::vector<std::string> notes;

  // ---- who is who -------------------------------------------------------------------
  const Mention* movable = nullptr;  // what to pick
  std::vector<const Mention*> named_movables;
  const Mention* src = nullptr;
  const Mention* tgt = nullptr;
  const Mention* on_top = nullptr;
  const Mention* next_to = nullptr;
  std::string side;
  // A type phrase narrowed to one object by colour, material or label names that object.
  std::vector<Mention> narrowed = a.mentions;
  for (auto& m : narrowed) {
    if (m.kind != Mention::Kind::kType || m.names.empty() || !idx.is_movable_type(m.type)) continue;
    const std::size_t all = idx.of_type(m.type).size();
    if (m.names.size() == 1 && !m.plural && m.count <= 1) {
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && !m.plural && m.count <= 1 && m.definite &&
               std::any_of(ans.names.begin(), ans.names.end(), [&](const std::string& n) { return contains(m.names, n); })) {
      // the reply to "Which red block do you mean?" picks one
      for (const auto& n : ans.names) {
        if (contains(m.names, n)) {
          m.names = {n};
          break;
        }
      }
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && !m.plural && m.count <= 1 && m.definite) {
      std::string phrase;
      for (std::size_t k = m.begin; k <= m.head; ++k) {
        if (is_determiner(a.at(k))) continue;
        phrase += (phrase.empty() ? "" : " ") + a.raw(k);
      }
      return clarify("Which " + phrase + " do you mean: " + or_list(m.names) + "?", m.names);
    } else if (m.names.size() < all && !m.plural && m.count <= 1) {
      m.names.resize(1);
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && m.plural && m.count == 0) {
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    }
  }
  for (const auto& m : narrowed) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    const std::string prep = prep_before(a, m);
    const bool mov = is_movable(a, m);
    if (mov && m.kind == Mention::Kind::kMissing) {
      auto cands = idx.of_type(m.type);
      if (cands.size() > 6) cands.resize(6);
      return clarify("There is no " + m.missing + " here. Which " + m.type + " do you mean: " + or_list(cands) + "?",
                     cands);
    }
    if (mov) {
      if (prep == "on_top_of" || ((prep == "on" || prep == "onto" || prep == "atop" || prep == "over" || prep == "upon") &&
                                  (movable || !named_movables.empty()) && m.kind == Mention::Kind::kObject && m.by_name)) {
        on_top = &m;
        continue;
      }
      if (prep == "next_to" || prep == "beside" || prep == "alongside" || prep == "by" ||
          prep.rfind("side_", 0) == 0 || prep == "behind" || prep == "against") {
        if (movable || !named_movables.empty()) {
          next_to = &m;
          if (prep.rfind("side_", 0) == 0) side = prep.substr(5);
          if (prep == "behind") side = "forward";
          continue;
        }
      }
      if (m.kind == Mention::Kind::kObject && m.by_name) {
        named_movables.push_back(&m);
        if (!movable) movable = &m;
      } else if (!movable) {
        movable = &m;
      }
      continue;
    }
    // a support
    if (prep == "from" || prep == "off" || prep == "out") {
      src = &m;
      continue;
    }
    // "the bricks on Table 1": a relation naming where they are
    const Mention* prev = movable;
    if (prev && prev->end == m.begin - 1 && (prep == "on" || prep == "in" || prep == "at") && !src &&
        m.kind == Mention::Kind::kObject && m.names.size() == 1) {
      const std::string type = !prev->type.empty() ? prev->type : idx.type_of(prev->names[0]);
      if (!idx.on_support(type, m.names[0]).empty()) {
        src = &m;
        continue;
      }
    }
    if (!tgt) tgt = &m;
    else if (!src && (prep == "on" || prep == "in")) src = tgt, tgt = &m;
  }
  // A type word naming a support ("the table") used as both: a later target stays target.
  // "to its left", "on its right side": beside the object placed last
  Mention its_mention;
  // "its left", "on top": the object placed last, as a mention at word k (false when none).
  auto refer_to_last_placed = [&](std::size_t k) {
    const std::string n = antecedent(*a.ctx);
    if (n.empty()) return false;
    its_mention.kind = Mention::Kind::kObject;
    its_mention.names = {n};
    its_mention.by_name = true;
    its_mention.begin = k;
    its_mention.head = k;
    its_mention.end = k + 1;
    return true;
  };
  if (!next_to && !on_top && (movable || !named_movables.empty())) {
    for (std::size_t k = 1; k + 1 < a.size(); ++k) {
      if (a.raw(k) != "its" || !(a.at(k - 1) == "to" || a.at(k - 1) == "on" || a.at(k - 1) == "at")) continue;
      const std::string& d = a.at(k + 1);
      if (d != "left" && d != "right" && d != "front" && d != "back" && d != "side") continue;
      if (!refer_to_last_placed(k)) break;
      next_to = &its_mention;
      side = d == "front" ? "backward" : d == "back" ? "forward" : d == "side" ? "" : d;
      break;
    }
  }
  // "add one more brick on top": on top of the object placed last
  if (!next_to && !on_top && (movable || !named_movables.empty()) && op == "PLACE") {
    for (std::size_t k = 1; k < a.size(); ++k) {
      if (a.at(k) != "top" || a.at(k - 1) != "on" || a.at(k + 1) == "of") continue;
      if (!refer_to_last_placed(k)) break;
      on_top = &its_mention;
      break;
    }
  }
  // "next to brick 3 on the left", "beside it, on its right"
  if (next_to && side.empty()) {
    for (std::size_t k = next_to->end; k < a.size() && k < next_to->end + 4; ++k) {
      const std::string& d = a.at(k);
      const std::string& pv = a.at(k - 1);
      if (!(pv == "the" || pv == "its" || pv == "on" || pv == "to" || a.raw(k - 1) == "its")) continue;
      if (a.at(k + 1) == "edge" || a.at(k + 1) == "corner" || a.at(k + 1) == "of") break;
      if (d == "left" || d == "right") { side = d; break; }
      if (d == "front") { side = "backward"; break; }
      if (d == "back" || d == "behind") { side = "forward"; break; }
    }
  }
  // "stack block 1 on block 3", "line brick 2 up next to brick 1": a placement on or by an object.
  if (op != "PLACE" && (on_top || next_to) && !named_movables.empty()) op = "PLACE";
  if (op == "STACK" && on_top) op = "PLACE";  // "stack three bricks on brick 9"

  // ---- object type ------------------------------------------------------------------
  std::string type;
  if (movable) type = !movable->type.empty() ? movable->type : idx.type_of(movable->names[0]);
  if (type.empty() && !ans.type.empty()) type = ans.type;

  // ---- source ---------------------------------------------------------------------------
  std::string source;
  auto pick_answer = [&](const std::vector<std::string>& cands) -> std::string {
    for (const auto& n : ans.names) {
      if (cands.empty() || contains(cands, n)) return n;
    }
    return "";
  };
  if (src) {
    if (src->kind == Mention::Kind::kMissing) {
      std::vector<std::string> cands = src->type.empty() ? idx.supports() : idx.of_type(src->type);
      if (cands.empty()) cands = idx.supports();
      source = pick_answer(cands);
      if (source.empty()) {
        return clarify("There is no " + src->missing + " here. Which " + (src->type.empty() ? std::string("one") : src->type) +
                           " do you mean: " + or_list(cands) + "?", cands);
      }
    } else if (src->names.size() == 1) {
      source = src->names[0];
    } else {
      std::vector<std::string> cands;
      for (const auto& n : src->names) {
        if (type.empty() || !idx.on_support(type, n).empty()) cands.push_back(n);
      }
      if (cands.size() == 1) {
        source = cands[0];
      } else {
        if (cands.empty()) cands = src->names;
        source = pick_answer(cands);
        if (source.empty()) return clarify("Which one should I take them from: " + or_list(cands) + "?", cands);
      }
    }
  }
  if (type.empty()) {
    // What lies on the source, else the most common movable type in the scene.
    std::vector<std::string> cands;
    for (const auto& t : idx.movable_types()) {
      if (source.empty() || !idx.on_support(t, source).empty()) cands.push_back(t);
    }
    if (cands.size() == 1) {
      type = cands[0];
    } else if (cands.empty()) {
      return reject("There is nothing here I can pick up and place.");
    } else {
      std::vector<std::string> pl;
      for (const auto& t : cands) pl.push_back(plural(t));
      return clarify("Which objects should I use: " + or_list(pl) + "?", pl);
    }
    conf -= 0.03;
  }
  if (source.empty() && (named_movables.empty() || op != "PLACE")) {
    std::vector<std::string> cands = idx.sources_of(type);
    if (tgt && tgt->kind == Mention::Kind::kObject && tgt->names.size() == 1 && cands.size() > 1) {
      cands.erase(std::remove(cands.begin(), cands.end(), tgt->names[0]), cands.end());
    }
    if (cands.size() == 1) {
      source = cands[0];
    } else if (cands.empty()) {
      return reject("There are no " + plural(type) + " in this scene to pick up.");
    } else {
      source = pick_answer(cands);
      if (source.empty())
        return clarify("Where should I take the " + plural(type) + " from: " + or_list(cands) + "?", cands);
    }
  }

  // ---- target -----------------------------------------------------------------------------
  std::string target;
  std::vector<std::string> target_cands;
  std::string support_type = tgt && !tgt->type.empty() ? tgt->type : "";
  for (const auto& n : idx.supports()) {
    if (n == source) continue;
    if (!support_type.empty() && idx.type_of(n) != support_type) continue;
    target_cands.push_back(n);
  }
  if (target_cands.empty()) {
    for (const auto& n : idx.supports()) {
      if (n != source) target_cands.push_back(n);
    }
  }
  const bool needs_target = !(op == "PLACE" && (on_top || next_to));
  const std::string what = op == "WALL" ? "build the wall" : op == "GRID" ? "lay out the grid"
                         : op == "LINEAR" ? "line them up" : op == "STACK" ? "build the stack"
                         : "put them";
  if (tgt) {
    if (tgt->kind == Mention::Kind::kMissing) {
      std::vector<std::string> all = tgt->type.empty() ? idx.supports() : idx.of_type(tgt->type);
      if (all.empty()) all = idx.supports();
      target = pick_answer(all);
      if (target.empty())
        return clarify("There is no " + tgt->missing + " here. Which " + (tgt->type.empty() ? std::string("one") : tgt->type) +
                           " do you mean: " + or_list(all) + "?",
                       all);
    } else if (tgt->names.size() == 1) {
      target = tgt->names[0];
    } else {
      std::vector<std::string> cands;
      for (const auto& n : tgt->names) {
        if (n != source) cands.push_back(n);
      }
      if (cands.size() == 1) {
        target = cands[0];
        conf -= 0.02;
      } else {
        target = pick_answer(cands);
        if (target.empty())
          return clarify("Which " + (tgt->type.empty() ? std::string("one") : tgt->type) + " should I " + what +
                             " on: " + or_list(cands) + "?",
                         cands);
      }
    }
  } else if (needs_target) {
    if (const std::string where = unknown_destination(a); !where.empty()) {
      return clarify("There is no " + where + " here. Where should I " + what + ": " + or_list(target_cands) + "?",
                     target_cands);
    }
    if (target_cands.size() == 1) {
      target = target_cands[0];
      conf -= 0.03;
    } else {
      target = pick_answer(target_cands);
      if (target.empty()) {
        if (target_cands.empty()) return reject("There is no other table or surface here to put them on.");
        return clarify("Where should I " + what + ": " + or_list(target_cands) + "?", target_cands);
      }
    }
  }
  if (!source.empty() && source == target) {
    std::vector<std::string> others;
    for (const auto& n : target_cands) {
      if (n != source) others.push_back(n);
    }
    target = pick_answer(others);
    if (target.empty()) {
      return clarify("The " + plural(type) + " are already on " + source + ". Where should I " + what +
                         (others.empty() ? std::string("?") : ": " + or_list(others) + "?"),
                     others);
    }
  }

  // ---- lengths, anchor, options -----------------------------------------------------
  std::vector<Length> lengths = find_lengths(a.w());
  auto near_word = [&](const Length& l, std::initializer_list<std::string_view> words, std::size_t window) {
    const std::size_t lo = l.begin > window ? l.begin - window : 0;
    for (std::size_t k = lo; k < l.end + window && k < a.size(); ++k) {
      for (auto wd : words) {
        if (a.at(k) == wd || a.raw(k) == wd) return true;
      }
    }
    return false;
  };
  auto anchor = find_anchor(a);
  // "next to X" / "to the left of X" is a side of an object, not an anchor of the target.
  if (anchor && next_to && anchor->end + 2 >= next_to->begin && anchor->begin < next_to->begin) anchor.reset();
  // "from the left edge of the table" with a source "from": an anchor only when not a source
  const Sizes c = read_sizes(a, op, lengths);
  json p = {{"op", op}};
  if (!source.empty()) p["source"] = source;
  if (!target.empty()) p["target"] = target;
  const int available = source.empty() ? 0 : static_cast<int>(idx.on_support(type, source).size());
  int explicit_count = movable && movable->count > 0 ? movable->count : 0;
  if (!explicit_count && movable && movable->kind == Mention::Kind::kObject && movable->names.size() > 1)
    explicit_count = static_cast<int>(movable->names.size());

  if (op == "WALL") {
    p["object_type"] = type;
    int layers = c.layers ? c.layers : c.high;
    int per = c.per_layer;
    if (c.cross_a && !layers && !per) {
      per = c.cross_a;
      layers = c.cross_b;
    }
    int total = explicit_count && explicit_count != per ? explicit_count : c.total;
    if (ans.layers) layers = ans.layers;
    if (ans.per_layer) per = ans.per_layer;
    if (!layers && !per && ans.count && total) layers = ans.count;
    const int pool = total ? total : available;
    if (layers && !per && pool && pool % layers == 0) {
      per = pool / layers;
      conf -= total ? 0.05 : 0.12;
    } else if (per && !layers && pool && pool % per == 0) {
      layers = pool / per;
      conf -= total ? 0.05 : 0.12;
    }
    if (!layers || !per) {
      auto choices = factor_choices(pool ? pool : 9);
      return clarify("How many layers should the wall have, and how many " + plural(type) + " per layer?", choices);
    }
    p["layers"] = layers;
    p["per_layer"] = per;
    if (a.has("running") || a.has_seq("offset layer") || a.has_raw("staggered") ||
        a.has_seq("half bond") || a.has_raw("interlocking") || a.has_raw("overlapping"))
      p["bond"] = "running";
    else if (a.has_seq("stack bond") || a.has_raw("aligned") || a.has_seq("straight joints"))
      p["bond"] = "stack";
    for (const auto& l : lengths) {
      if (near_word(l, {"joint", "mortar", "gap", "gaps", "apart", "between", "spacing", "spaced"}, 3)) {
        if (l.metres > 0.012 + 1e-12)
          return clarify("A joint can be at most 12 mm wide. What joint width should I use?",
                         {"10 mm joints", "no joints"});
        p["joint_gap_m"] = l.metres;
      }
    }
    if (a.has_seq("front to back") || a.has_seq("back to front") || a.has_seq("along the left") ||
        a.has_seq("along the right") || a.has_raw("lengthwise") || a.has_raw("depthwise"))
      p["along"] = "front_back";
    else if (a.has_seq("left to right") || a.has_seq("right to left") || a.has_seq("along the front") ||
             a.has_seq("along the back"))
      p["along"] = "left_right";
    if (anchor) p["anchor"] = anchor->anchor;
  } else if (op == "GRID") {
    p["object_type"] = type;
    int rows = c.rows, cols = c.columns;
    if (c.cross_a) {
      rows = c.cross_a;
      cols = c.cross_b;
    }
    if (ans.rows) rows = ans.rows, cols = ans.columns;
    int total = explicit_count ? explicit_count : c.total;
    const int pool = total ? total : available;
    if (rows && !cols && pool && pool % rows == 0) cols = pool / rows, conf -= 0.08;
    if (cols && !rows && pool && pool % cols == 0) rows = pool / cols, conf -= 0.08;
    if (!rows && !cols && pool) {
      const int r = static_cast<int>(std::lround(std::sqrt(pool)));
      if (r * r == pool) rows = cols = r, conf -= total ? 0.05 : 0.12;
    }
    if (!rows || !cols) {
      return clarify("How many rows and columns should the grid have?", grid_choices(pool ? pool : 9));
    }
    if (rows > 100 || cols > 100) return reject("A grid can have at most 100 rows and 100 columns.");
    p["rows"] = rows;
    p["columns"] = cols;
    for (const auto& l : lengths) {
      if (l.metres > 0.5) return clarify("The gap between objects can be at most 0.5 m. What gap should I use?", {"2 cm", "5 cm"});
      p["gap_m"] = l.metres;
    }
    if (a.has_seq("no gap") || a.has_seq("no gaps") || a.has_raw("touching") || a.has_raw("tight"))
      p["gap_m"] = 0.0;
    if (anchor) p["anchor"] = anchor->anchor;
  } else if (op == "LINEAR" && !named_movables.empty() && !target.empty() && !p.contains("spacing_m") &&
             lengths.empty()) {
    // Named objects in a row: put them down side by side.
    json objs = json::array();
    for (const auto* m : named_movables) {
      for (const auto& n : m->names) objs.push_back(n);
    }
    json q = {{"op", "PLACE"}, {"objects", objs}, {"target", target}};
    if (anchor) q["anchor"] = anchor->anchor;
    return program(json::array({q}), conf);
  } else if (op == "LINEAR") {
    p["object_type"] = type;
    int count = explicit_count ? explicit_count : c.total;
    if (!count && ans.count) count = ans.count;
    if (!count) {
      if (available == 0) return clarify("How many " + plural(type) + " should I line up?", {"3", "5"});
      count = available;
      conf -= 0.1;
    }
    p["count"] = count;
    const bool perpendicular = a.has("perpendicular") || a.has_seq("end to end") || a.has_raw("lengthwise");
    const bool parallel = a.has("parallel") || a.has_seq("side by side");
    if (perpendicular) p["orientation"] = "perpendicular";
    else if (parallel) p["orientation"] = "parallel";
    for (const auto& l : lengths) {
      if (l.metres < 0.01 || l.metres > 2.0)
        return clarify("The spacing must be between 1 cm and 2 m, centre to centre. What spacing should I use?",
                       {"30 cm apart", "evenly spaced"});
      double spacing = l.metres;
      if (near_word(l, {"gap", "gaps", "between"}, 3) && !near_word(l, {"centre", "center", "apart"}, 3)) {
        // a gap between neighbours: add the object's width along the row
        const auto names = idx.of_type(type);
        if (!names.empty()) {
          const auto* o = idx.scene().find(names[0]);
          const double wid = perpendicular ? std::max(o->size.x(), o->size.y()) : std::min(o->size.x(), o->size.y());
          spacing += wid;
        }
      }
      p["spacing"] = "fixed";
      p["spacing_m"] = std::min(spacing, 2.0);
    }
    if (!p.contains("spacing") && (a.has("even") || a.has("spaced"))) p["spacing"] = "even";
    if (a.has_seq("front to back") || a.has_seq("back to front") || a.has_seq("along the left") ||
        a.has_seq("along the right") || a.has_raw("depthwise"))
      p["along"] = "front_back";
    else if (a.has_seq("left to right") || a.has_seq("right to left") || a.has_seq("along the front") ||
             a.has_seq("along the back"))
      p["along"] = "left_right";
    if (anchor) {
      std::string an = anchor->anchor;
      if (an.size() > 5 && an.substr(an.size() - 5) == "_side") an = an.substr(0, an.size() - 5) + "_edge";
      p["start"] = an;
    } else if (a.has_seq("right to left")) {
      p["start"] = "right_edge";
    } else if (a.has_seq("back to front")) {
      p["start"] = "back_edge";
    } else if (a.has_seq("front to back")) {
      p["start"] = "front_edge";
    }
  } else if (op == "STACK" && !named_movables.empty() && !target.empty() &&
             !(movable && movable->kind == Mention::Kind::kType && movable->plural)) {
    // Named objects: the first on the target, the others on top of it, in the order given.
    std::vector<std::string> names;
    for (const auto* m : named_movables) {
      for (const auto& n : m->names) {
        if (!contains(names, n)) names.push_back(n);
      }
    }
    json first = {{"op", "PLACE"}, {"objects", json::array({names[0]})}, {"target", target}};
    if (anchor) first["anchor"] = anchor->anchor;
    json prog = json::array({first});
    if (names.size() > 1) {
      json rest = json::array();
      for (std::size_t k = 1; k < names.size(); ++k) rest.push_back(names[k]);
      prog.push_back({{"op", "PLACE"}, {"objects", rest}, {"on_top_of", names[0]}});
    }
    return program(prog, conf);
  } else if (op == "STACK") {
    p["object_type"] = type;
    int count = explicit_count ? explicit_count : (c.total ? c.total : c.high);
    if (!count && ans.count) count = ans.count;
    if (!count) {
      if (available == 0) return clarify("How many " + plural(type) + " should I stack?", {"3", "5"});
      count = available;
      conf -= 0.08;
    }
    p["count"] = count;
    if (anchor) p["anchor"] = anchor->anchor;
  } else {  // PLACE
    json q = {{"op", "PLACE"}};
    if (!named_movables.empty()) {
      json objs = json::array();
      for (const auto* m : named_movables) {
        for (const auto& n : m->names) objs.push_back(n);
      }
      q["objects"] = objs;
    } else {
      q["source"] = source;
      q["object_type"] = type;
      int count = explicit_count ? explicit_count : c.total;
      if (!count && movable && movable->plural) count = available, conf -= 0.08;
      if (!count) count = 1;
      q["count"] = count;
    }
    if (on_top) {
      if (on_top->kind == Mention::Kind::kMissing) {
        auto cands = idx.of_type(on_top->type);
        return clarify("There is no " + on_top->missing + " here. Which one do you mean: " + or_list(cands) + "?", cands);
      }
      q["on_top_of"] = on_top->names[0];
    } else if (next_to) {
      if (next_to->kind == Mention::Kind::kMissing) {
        auto cands = idx.of_type(next_to->type);
        return clarify("There is no " + next_to->missing + " here. Which one do you mean: " + or_list(cands) + "?", cands);
      }
      q["next_to"] = next_to->names[0];
      if (is_compass(side)) {
        // "north of block 5": the side of the support's frame that points that way
        std::string sup = idx.scene().support_of(next_to->names[0]);
        for (const auto& t : a.ctx->plan_tasks) {
          if (contains(t.objects, next_to->names[0]) && !t.target.empty()) sup = t.target;
        }
        while (!sup.empty() && idx.is_movable_type(idx.type_of(sup))) sup = idx.scene().support_of(sup);
        const auto* so = sup.empty() ? nullptr : idx.scene().find(sup);
        const double yaw = so ? std::atan2(so->X_WO.linear()(1, 0), so->X_WO.linear()(0, 0)) : 0.0;
        const double want = side == "east" ? 0.0 : side == "north" ? M_PI / 2 : side == "west" ? M_PI : side == "south" ? -M_PI / 2 : 99;
        if (want < 10) {
          const double rel = std::remainder(want - yaw, 2 * M_PI);  // angle in the support's frame
          const int q4 = static_cast<int>(std::lround(rel / (M_PI / 2)));
          if (std::fabs(rel - q4 * M_PI / 2) < 0.05) {
            side = q4 == 0 ? "right" : q4 == 1 ? "forward" : (q4 == 2 || q4 == -2) ? "left" : "backward";
          }
        }
      }
      if (!side.empty()) q["side"] = side;
    } else {
      if (target.empty()) {
        if (target_cands.size() == 1) target = target_cands[0];
        else return clarify("Where should I put them: " + or_list(target_cands) + "?", target_cands);
      }
      q["target"] = target;
      if (anchor) q["anchor"] = anchor->anchor;
    }
    p = q;
  }
  return program(json::array({p}), conf);
}

// "on the moon", "onto the floor": a destination word the scene has no object for. The
// interpreter must ask rather than guess a table.
std::string unknown_destination(const Analysis& a) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r != "on" && r != "onto" && r != "into" && r != "in" && r != "to" && r != "at") continue;
    std::size_t j = i + 1;
    while (j < a.size() && (a.raw(j) == "the" || a.raw(j) == "a" || a.raw(j) == "an" || a.raw(j) == "that" ||
                            a.raw(j) == "this" || a.raw(j) == "my" || a.raw(j) == "our")) ++j;
    if (j >= a.size()) continue;
    if (a.in_mention[j] || a.w()[j].is_num) continue;
    const std::string& word = a.raw(j);
    if (word.size() < 3 || !std::isalpha(static_cast<unsigned char>(word[0]))) continue;
    static const char* const kPlaces[] = {"floor", "ground", "shelf", "chair", "desk", "bench", "counter",
                                          "cart", "trolley", "box", "crate", "truck", "roof", "moon"};
    bool place_noun = false;
    for (const char* pn : kPlaces) place_noun = place_noun || word == pn || word == std::string(pn) + "s";
    if (!a.index->type_of_word(word).empty()) continue;  // a kind of object in the scene
    if (place_noun || (!is_known_word(word) && !a.w()[j].corrected)) return word;
  }
  return "";
}

}  // namespace mortar::interpret::internal
