#include "task_parse.hpp"

#include "refine_parts.hpp"

#include "filter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "fill_beside.hpp"
#include "fill_order.hpp"
#include "layout_beside.hpp"
#include "compass_corner.hpp"
#include "mortar/primitives/primitives.hpp"
#include "sizes.hpp"
#include "spacing.hpp"
#include "standing_kept.hpp"
#include "task_frame.hpp"
#include "supply_choice.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;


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
      if (!place || (a.raw(m.head) != "it" && a.raw(m.head) != "them" && a.raw(m.head) != "that" &&
                     a.raw(m.head) != "those" && a.raw(m.head) != "these"))
        continue;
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
    // "take one off": fewer on the planned structure, nothing new to pick
    if (a.at(i) == "pick" && !(a.raw(i + 2) == "off" && (a.w()[i + 1].is_num || a.raw(i + 1) == "one"))) return true;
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
    // "into a tower", "in one tower", "as a single row"
    const std::size_t n = a.at(i + 2) == "single" ? i + 3 : i + 2;
    const std::string& t = a.at(n);
    const bool task_noun = t == "wall" || t == "grid" || t == "line" || t == "row" || t == "stack";
    if (task_noun && (a.at(i + 1) == "a" || a.at(i + 1) == "an" || a.raw(i + 1) == "one") &&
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

namespace {

// "three blocks stacked on the shelf", "the beams piled up on the table": a participle that is
// the task when no verb is said (with one, "move the bricks stacked on the pallet", it says
// where they are).
bool stacked_with_no_verb(const Analysis& a) {
  if (!(a.has_raw("stacked") || a.has_raw("piled") || a.has_raw("stacking") || a.has_raw("piling"))) return false;
  return !(a.has("put") || a.has("pick") || a.has("build") || a.has("move") || a.has("rotate") || a.has("align"));
}

// "3 beams on the table, 150 mm gaps", "four blocks with gaps of 5 cm": a gap said for several
// new objects lines them up.
bool spacing_for_several(const Analysis& a) {
  bool several = false;  // "3 beams", "four blocks": new objects counted, not "it" or "them"
  for (const auto& m : a.mentions) {
    const std::string t = !m.type.empty() ? m.type : a.index->type_of(m.names.empty() ? "" : m.names[0]);
    several = several || (m.kind != Mention::Kind::kPronoun && m.count >= 2 && a.index->is_movable_type(t));
  }
  if (!several || !is_creation(a)) return false;
  for (const auto& l : find_lengths(a.w())) {
    const bool gap_after = a.at(l.end) == "gap" || (a.at(l.end) == "clear" && a.at(l.end + 1) == "gap");
    const bool gap_before = l.begin >= 2 && a.at(l.begin - 1) == "of" && a.at(l.begin - 2) == "gap";
    if (gap_after || gap_before) return true;
  }
  return false;
}

// "3 blocks stacked on the shelf": the participle after the counted objects, with no verb
// before it, is the task ("the bricks stacked on the pallet" with a verb says where they are).
bool stacked_as_said(const Analysis& a) {
  if (a.has("put") || a.has("move") || a.has("build") || a.has("pick")) return false;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.count < 2 || a.raw(m.end) != "stacked") continue;
    if (a.index->is_movable_type(!m.type.empty() ? m.type : a.index->type_of(m.names.empty() ? "" : m.names[0])))
      return true;
  }
  return false;
}

}  // namespace

std::string detect_task(const Analysis& a) {
  auto stack_word_free = [&]() {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.at(i) == "stack" && !a.in_mention[i]) return true;
    }
    return false;
  };
  // "clear of the wall", "behind the tower": a structure named as a place is no task
  auto as_place = [&](std::size_t i) {
    if (i < 2 || !(a.at(i - 1) == "the" || a.at(i - 1) == "that" || a.raw(i - 1) == "existing")) return false;
    const std::string& p = a.raw(i - 2);
    return p == "of" || p == "behind" || p == "beside" || p == "from" || p == "near" || p == "past" ||
           p == "alongside" || p == "against";
  };
  // "the wall table" is a table: a name's words are no task word
  auto in_name = [&](std::size_t i) {
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kObject && m.by_name && i >= m.begin && i < m.end) return true;
    }
    return false;
  };
  // "the back-row cubes": a row that says which objects, inside their mention
  auto in_modifier = [&](std::size_t i) {
    for (const auto& m : a.mentions) {
      if (m.kind != Mention::Kind::kPronoun && i >= m.begin && i < m.head) return true;
    }
    return false;
  };
  auto free_word = [&](std::string_view canon) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      if ((a.at(i) == canon || a.raw(i) == canon) && !a.in_mention[i] && !as_place(i) && !in_name(i) &&
          !(canon == "row" && in_modifier(i)))
        return true;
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
  if (free_word("layer")) return "WALL";  // not "the course table"
  // rows: "3 rows of 3" is a grid; "in a row" / "one row" a line
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) != "row") continue;
    if (a.raw(i) == "rows" && i > 0 && is_int(a.w()[i - 1]) && a.w()[i - 1].num > 1) return "GRID";
  }
  if (free_word("line") || free_word("row") || a.has_seq("side by side") || a.has_raw("linear") ||
      a.has_raw("lined") || a.has_raw("lining") || a.has_seq("end to end") ||
      a.has("apart") || (a.has("even") && a.has("spaced")) || a.has_raw("centres") || a.has_raw("centers") ||
      a.has_seq("on centre") || a.has_seq("on center") || a.has_seq("between them") || a.has_seq("between each") || a.has_seq("centre to centre") || a.has_raw("pitch") ||
      a.has_raw("oc") || a.has_seq("c / c") || a.has_seq("in a line") ||
      (a.has_seq("in line") && !a.has_seq("in line with")) ||
      a.has_seq("next to each other") || a.has_seq("next to one another") || a.has_seq("one next to the other") ||
      a.has_seq("one next to another") || a.has_seq("beside each other") || a.has_seq("beside one another") ||
      a.has_seq("one after the other") || a.has_seq("one after another") || a.has_seq("alongside each other") ||
      a.has_seq("one beside the other") || a.has_seq("one beside other") || a.has_seq("one beside another") ||
      a.has_seq("one next to other") || spacing_for_several(a) || gap_with_a_size(a) || says_butt_jointed(a))
    return "LINEAR";
  if ((a.raw(0) == "run" || a.raw(0) == "runs") && a.has("along")) return "LINEAR";  // "run 4 bricks along the front"
  if (stack_word_free() || free_word("tower") || stacked_as_said(a) || free_word("pile") || a.has_raw("heap") ||
      a.has_seq("on top of each other") || a.has_seq("on top of one another") ||
      a.has_seq("one on top of another") || a.has_seq("one on top of the other") || a.has_seq("one on another") ||
      a.has_seq("one on the other") || a.has_seq("one on other") || a.has_seq("one over the other") ||
      a.has_seq("one over other") || a.has_seq("one on top of other") || a.has_seq("on top of the next") || a.has_seq("one above the other"))
    return "STACK";
  if (a.has("column") && !a.has("row")) return "STACK";
  if (a.has("even") || a.has("spaced")) return "LINEAR";
  auto running = [&](std::string_view seq) {  // "centred left to right" says where, not which way
    const std::size_t k = a.find_seq(seq);
    return k < a.size() && !(k > 0 && a.at(k - 1) == "center");
  };
  if ((a.has("put") || a.has("move")) && (running("front to back") || running("back to front") ||
                                          running("left to right") || running("right to left")))
    return "LINEAR";  // "put three beams on the table running front to back"
  if (stacked_with_no_verb(a)) return "STACK";  // "3 blks stacked on the shelf"
  if (a.has("put") || a.has("pick") || a.has("build") || a.has("move") || a.has_raw("stick") ||
      a.has_raw("drop"))
    return "PLACE";
  // "red block on top, blue at the bottom, green in between": a tower said by its order alone
  int named = 0;  // "the black one": one object, by name or by what it is like
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && m.names.size() == 1 && is_movable(a, m)) ++named;
  }
  if (named >= 2 && (a.has_raw("bottom") || a.has_raw("base")) &&
      (a.has_raw("top") || a.has_raw("between") || a.has_seq("on it") || a.has_seq("on that")))
    return "STACK";
  // the table of operations: a task's own nouns, for words the rules above do not know
  for (const auto& op : primitives::operations()) {
    if (op.kind != primitives::OpKind::kTask || op.name == "PLACE" || op.name == "CONTINUE") continue;
    for (const auto& noun : op.nouns) {
      if (noun.find(' ') != std::string::npos ? a.has_seq(noun) : free_word(noun)) return op.name;
    }
  }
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
  bool leading = true;
  for (const auto& p : orig) {
    // that turn's own UNDO went back to where one step back now lands: it is not made again
    if (leading && p.value("op", "") == "UNDO") continue;
    leading = false;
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
// What a change of the planned task says, read by change_previous_task().
struct TaskChange {
  std::size_t turn;
  const json* prev;
  bool pronoun;
  bool determined;
  bool more;
  bool fewer;
  bool taller;
  bool spacing;
  bool gap;
  bool pitch;
  double spacing_m;
  int delta;
  std::string new_anchor;
};

// The planned task again with what the words change (counts, spacing, anchor, place).
std::optional<Interpretation> apply_change(const Analysis& a, const std::string& op, const Sizes& c, const TaskChange& w) {
  const auto turn = w.turn;
  const auto prev = w.prev;
  const auto pronoun = w.pronoun;
  const auto determined = w.determined;
  const auto more = w.more;
  const auto fewer = w.fewer;
  const auto taller = w.taller;
  const auto spacing = w.spacing;
  const auto gap = w.gap;
  const auto pitch = w.pitch;
  const auto spacing_m = w.spacing_m;
  const auto delta = w.delta;
  const std::string& new_anchor = w.new_anchor;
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
      if (m.names.size() == 1 && (prep == "on" || prep == "onto" || prep == "to" || prep == "into") &&
          !names_goal_or_frame(a, m))
        places.push_back(m.names[0]);
    }
    if (places.size() == 1 && places[0] != p.value("target", "") && places[0] != p.value("source", "")) {
      p["target"] = places[0];
      changed = true;
    }
  }
  if (spacing && op == "LINEAR") {
    double s = spacing_m;
    if (gap && !pitch) {  // a gap between neighbours: add the width of an object across the row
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
    if (delta != 0 && nl == std::abs(delta) && !np) nl = layers + delta;  // "2 more courses", "a course shorter"
    if (!nl && !np && c.course_ordinal > layers) nl = c.course_ordinal;  // "put a third course on top"
    if (more && !nl && !np && !a.has_seq("per layer") && !a.has_seq("each layer")) nl = layers + 1;
    if (more && !nl && !np) np = per + 1;
    if (fewer && !nl && !np) nl = layers - 1;
    if (!nl && !np && c.total && !delta && c.total % std::max(1, layers) == 0) np = c.total / std::max(1, layers);
    if (delta && !nl && !np) {  // "two bricks taller" adds layers, "longer" adds per layer
      if ((a.has_raw("longer") || a.has_raw("wider") || a.has_raw("shorter")) && !a.has("layer")) np = per + delta;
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
  for (std::size_t i = 0; i + 1 < a.size() && delta == 0; ++i) {
    // "make it one higher", "two longer": a bare count right before the comparative
    const std::string& nx = a.raw(i + 1);
    if (is_whole(a.w()[i]) && a.w()[i].num >= 1 && (nx == "taller" || nx == "higher" || nx == "longer" || nx == "wider"))
      delta = static_cast<int>(a.w()[i].num);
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
  const bool fewer = a.has_seq("one off") || a.has_seq("take off one") || a.has_seq("remove one") ||
                     a.has_seq("fewer layer") || a.has_seq("less layer") || a.has_seq("remove a layer") ||
                     a.has_seq("remove the top layer") || a.has_seq("take off a layer") || a.has_seq("one fewer") ||
                     a.has_seq("one less");
  const bool taller = a.has_raw("taller") || a.has_raw("higher") || a.has_raw("longer") || a.has_raw("wider") ||
                      a.has_raw("bigger") || a.has_raw("shorter") || a.has_raw("lower") || a.has_raw("smaller");
  // "20 cm apart", "space them 30 cm apart", "with 5 cm gaps instead"
  bool spacing = false, gap = false, pitch = false;
  double spacing_m = 0.0;
  for (const auto& l : find_lengths(a.w())) {
    for (std::size_t k = l.begin > 3 ? l.begin - 3 : 0; k < l.end + 3 && k < a.size(); ++k) {
      if (a.at(k) == "apart" || a.at(k) == "spaced" || a.at(k) == "gap" || is_pitch_word(a, k)) {
        spacing = true;
        spacing_m = l.metres;
        gap = gap || is_gap_word(a, k);
        pitch = pitch || is_pitch_word(a, k);
      }
    }
  }
  if (op != "LINEAR" && op != "GRID") spacing = false;
  bool source_named = false;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && !is_movable(a, m) && prep_before(a, m) == "from") source_named = true;
  }
  for (std::size_t i = 0; i + 2 < a.size() && !delta && op == "WALL"; ++i) {  // "one course taller", "a layer lower"
    const int n = a.w()[i].is_num && a.w()[i].num >= 1 ? static_cast<int>(a.w()[i].num) : a.raw(i) == "a" ? 1 : 0;
    if (!n || a.at(i + 1) != "layer") continue;
    const std::string& cmp = a.raw(i + 2);
    if (cmp == "taller" || cmp == "higher" || cmp == "more") delta = n;
    if (cmp == "shorter" || cmp == "lower" || cmp == "less" || cmp == "fewer") delta = -n;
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
        m.names.size() == 1 && m.names[0] != prev->value("target", "") && !names_goal_or_frame(a, m))
      place_named = true;
  }
  if (own || source_named || !(pronoun || determined || a.has_raw("instead") || more || fewer || spacing || delta ||
                               bond_word || !new_anchor.empty() || place_named || c.course_ordinal > 0))
    return std::nullopt;
  return apply_change(a, op, c, TaskChange{turn, prev, pronoun, determined, more, fewer, taller, spacing, gap, pitch, spacing_m, delta, new_anchor});
}

}  // namespace

std::optional<Interpretation> parse_task_change(const Analysis& a, const std::string& op) {
  if (op == "PLACE" || op.empty()) return std::nullopt;
  return change_previous_task(a, op, read_sizes(a, op, find_lengths(a.w())));
}


Interpretation parse_task(const Analysis& a, const std::string& op_in) {
  if (op_in != "PLACE") {
    const Sizes c0 = read_sizes(a, op_in, find_lengths(a.w()));
    if (auto r = change_previous_task(a, op_in, c0)) return *r;
  }
  TaskFrame f(a, op_in);
  if (auto r = narrow_mentions(f)) return *r;
  if (auto r = beside_standing(f)) return *r;
  if (f.op == "STACK" || f.op == "PLACE") {
    if (auto r = ordered_tower(f)) return *r;
  }
  if (auto r = assign_roles(f)) return *r;
  place_references(f);
  if (auto r = resolve_source(f)) return *r;
  if (auto r = resolve_target(f)) return *r;
  read_layout_words(f);
  if (f.op == "PLACE" && pieces_lie_a_way(f)) {
    f.op = "LINEAR";  // read again as a row: its sizes and counts are a row's
    read_layout_words(f);
  }
  Interpretation r = f.op == "WALL"     ? fill_wall(f)
                     : f.op == "GRID"   ? fill_grid(f)
                     : f.op == "LINEAR" ? fill_linear(f)
                     : f.op == "STACK"  ? fill_stack(f)
                                        : fill_place(f);
  if (f.supply_question) {
    Interpretation asked = ask_supply_or_count(f, std::move(r), *f.supply_question, f.supply_cands);
    keep_standing(f, asked);
    return asked;
  }
  add_attribute_filter(f, r);
  place_by_standing(f, r);  // "…, to the right of the wall"
  anchor_compass_corner(f, r);  // "in the north-east corner"
  keep_standing(f, r);
  // a stated edge offset goes with the task that stands on the target
  if (r.kind == Interpretation::Kind::kProgram && f.position.is_object() && !f.position.empty()) {
    for (auto& p : r.primitives) {
      if (p.contains("target") && !p.contains("on_top_of") && !p.contains("next_to")) {
        p["position"] = f.position;
        // "close to the back side" is flush with that edge, not the middle of that half
        for (const char* axis : {"x", "y"}) {
          if (!f.position.contains(axis) || f.position[axis].value("offset_m", 0.0) > 0) continue;
          const std::string edge = f.position[axis].value("edge", "");
          if (p.value("anchor", "") == edge + "_side") p["anchor"] = edge + "_edge";
        }
        break;
      }
    }
  }
  return r;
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
