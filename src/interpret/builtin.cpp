// The built-in interpreter: guard -> follow-up of a question -> undo/reset -> correction ->
// refinement or task -> validation of the program against the schema and the scene.
#include <algorithm>
#include <cctype>

#include "standing_refs.hpp"
#include "step_order.hpp"
#include "topic_first.hpp"
#include "all_of_them.hpp"
#include "tower_ref.hpp"
#include "ellipsis.hpp"
#include "analysis.hpp"
#include "beyond_reach.hpp"
#include "deictic.hpp"
#include "edge_qualifier.hpp"
#include "tower_order.hpp"
#include "repeat_beside.hpp"
#include "patterns.hpp"
#include "fill_continue.hpp"
#include "fill_curves.hpp"
#include "move_standing.hpp"
#include "one_each.hpp"
#include "repeat_last.hpp"
#include "exceptions.hpp"
#include "fill_model.hpp"
#include "fill_query.hpp"
#include "unstack.hpp"
#include "reverse_order.hpp"
#include "row_direction.hpp"
#include "rambling.hpp"
#include "sequence_context.hpp"
#include "site_shorthand.hpp"
#include "non_requests.hpp"
#include "followup.hpp"
#include "placed_refs.hpp"
#include "guard.hpp"
#include "position.hpp"
#include "sizes.hpp"
#include "colour_initial.hpp"
#include "mortar/interpret/interpreter.hpp"
#include "mortar/primitives/primitives.hpp"
#include "refine_parse.hpp"
#include "refine_parts.hpp"
#include "task_parse.hpp"
#include "unreadable.hpp"
#include "standing_refs.hpp"

namespace mortar::interpret {

namespace internal {
namespace {

const char* const kNotATask =
    "That is not a building task I can plan. I can build walls, grids, rows and stacks, place "
    "objects, and move, rotate, align or undo what is planned.";

bool has_own_movable(const Analysis& a);

// True when the words give a wall's two sizes, so many long and so many high ("three long,
// one high"), with no verb: the size of a wall is its task.
bool says_wall_size(const Analysis& a) {
  const Sizes c = read_sizes(a, "WALL", find_lengths(a.w()));
  return c.per_layer > 0 && (c.high > 0 || c.layers > 0);
}
// True when the words name at least two movable objects by name or colour.
bool names_objects(const Analysis& a) {
  int n = 0;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun && m.names.size() == 1 &&
        a.index->is_movable_type(a.index->type_of(m.names[0])))
      ++n;
  }
  return n >= 2;
}
Interpretation interpret_core(std::string_view text, const Context& ctx, const SceneIndex& index,
                              const Answer& answer);

// "put the yellow block between the two red blocks": no primitive says "between"; offer the
// two neighbours, or take the one a reply picked.
std::optional<Interpretation> place_between(const Analysis& a, const Context& ctx, const SceneIndex& index,
                                            const Answer& answer) {
  const std::size_t bw = a.find("between");
  if (bw < a.size()) {
    // "put the yellow block between the two red blocks": no primitive says "between"; offer
    // the two neighbours
    std::vector<std::string> sides;
    for (const auto& m : a.mentions) {
      if (m.begin <= bw || m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing) continue;
      for (const auto& n : m.names) {
        if (sides.size() < 2) sides.push_back(n);
      }
    }
    std::string what;  // the words naming what to put ("the yellow block")
    for (const auto& m : a.mentions) {
      if (m.end > bw || m.kind == Mention::Kind::kMissing || !what.empty()) continue;
      for (std::size_t i = m.begin; i < m.end; ++i) what += (what.empty() ? "" : " ") + a.raw(i);
    }
    if (sides.size() == 2 && !what.empty()) {
      for (const auto& n : answer.names) {  // the reply picked one of the two
        if (n == sides[0] || n == sides[1]) return interpret_core("put " + what + " next to " + n, ctx, index, Answer{});
      }
      return clarify("I cannot place something exactly between two objects. Should it go next to " + sides[0] +
                         " or next to " + sides[1] + "?",
                     {"put " + what + " next to " + sides[0], "put " + what + " next to " + sides[1]});
    }
  }
  return std::nullopt;
}

// "move the robot 10 cm left": the robot is not something to plan.
std::optional<Interpretation> moves_the_robot(const Analysis& a) {
  for (std::size_t i = 1; i + 1 < a.size(); ++i) {
    if (a.at(i) != "robot" || a.w()[i].possessive || a.at(i + 1) == "frame") continue;
    const std::string& pv = a.at(i - 1);
    const std::string& pv2 = i > 1 ? a.at(i - 2) : a.at(a.size());
    if ((pv == "the" || pv == "your") && (pv2 == "move" || pv2 == "rotate" || pv2 == "raise" || pv2 == "lower"))
      return reject("I plan where the objects go; the robot's own motions follow from that plan. Tell me what to "
                    "do with the objects, for example \"move the wall 10 cm to the left\".");
  }
  return std::nullopt;
}

// "centre the wall", "please center it"; not "put it in the centre"
bool centre_as_verb(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) != "center") continue;
    const std::string& pv = i > 0 ? a.at(i - 1) : a.at(a.size());
    if (i == 0 || pv == "please" || pv == "and" || pv == "," || pv == "you" || pv == "now" || pv == "then" ||
        pv == "just" || pv == "also")
      return true;
  }
  return false;
}

// "red on blue", "from the top down: yellow, green, blue", "stack: black, orange, red": objects
// named with an order and no verb are a tower.
std::optional<Interpretation> terse_tower(const Analysis& a) {
  if (!names_objects(a) || !detect_task(a).empty()) return std::nullopt;
  const bool order = a.has_seq("top down") || a.has_seq("top to bottom") || a.has_seq("bottom up") ||
                     a.has_seq("bottom to top") || a.has_seq("from the bottom") || a.has_seq("from the top") ||
                     a.has_seq("bottom first") || a.has_seq("top first");
  // "purple at the top, then yellow, then green": a place in the tower, then the others in turn
  const bool placed = (a.has_seq("at the top") || a.has_seq("at the bottom") || a.has_seq("on the bottom") ||
                       a.has_seq("at the base") || a.has_seq("on top")) && a.has_raw("then");
  if (order || placed) return parse_task(a, "STACK");
  for (std::size_t k = 0; k + 1 < a.mentions.size(); ++k) {
    const auto& x = a.mentions[k];
    const auto& y = a.mentions[k + 1];
    const std::size_t gap = y.begin - x.end;
    const bool on = (gap == 1 && (a.at(x.end) == "on" || a.at(x.end) == "onto" || a.at(x.end) == "atop")) ||
                    (gap == 3 && a.at(x.end) == "on" && a.at(x.end + 1) == "top" && a.at(x.end + 2) == "of");
    if (on && x.kind != Mention::Kind::kPronoun && y.kind != Mention::Kind::kPronoun && x.names.size() == 1 &&
        y.names.size() == 1 && a.index->is_movable_type(a.index->type_of(x.names[0])) &&
        a.index->is_movable_type(a.index->type_of(y.names[0])))
      return parse_task(a, "PLACE");
  }
  return std::nullopt;
}

// "put the black cube 5 cm in from the front edge", "set the white one up against the back
// edge": an object not planned yet, put at an edge of the table it stands on.
bool unplanned_at_edge(const Analysis& a) {
  if (!read_position(a, find_lengths(a.w()))) return false;
  bool named = false;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kObject || m.names.size() != 1 || !a.index->is_movable_type(a.index->type_of(m.names[0])))
      continue;
    for (const auto& t : a.ctx->plan_tasks) {
      if (std::find(t.objects.begin(), t.objects.end(), m.names[0]) != t.objects.end()) return false;
    }
    named = true;
  }
  return named;
}

// The readers of a task or a change, once the quick readings of the analysed words have
// passed: which operation the words name decides the parser.
Interpretation route_task_or_change(const Analysis& a, const Context& ctx, const SceneIndex& index,
                                    const Answer& answer) {
  const std::string task = detect_task(a);
  const std::string ref = detect_refinement(a);
  const bool creation = is_creation(a);
  if (task == "PLACE" || ref == "MOVE") {
    if (auto r = place_between(a, ctx, index, answer)) return *r;
  }
  const bool center_verb = centre_as_verb(a);
  const bool explicit_change = ref == "ROTATE" || (ref == "ALIGN" && (a.has("align") || a.has_raw("flush") ||
                                                                       center_verb));
  if (auto r = moves_the_robot(a)) return *r;
  if (explicit_change && !creation && !(ref == "ALIGN" && task == "PLACE" && unplanned_at_edge(a)))
    return parse_refinement(a, ref);
  if ((task.empty() || task == "PLACE") && !creation && !ctx.plan_tasks.empty()) {
    // "make it 4 long", "make the gaps 3 cm", "now put two more on top": the last structure changes
    for (auto it = ctx.plan_tasks.rbegin(); it != ctx.plan_tasks.rend(); ++it) {
      if (it->op == "PLACE") continue;
      if (auto r = parse_task_change(a, it->op)) return *r;
      break;
    }
  }
  if (ref.empty() && !creation && !task.empty() &&
      (a.has("move") || a.has("raise") || a.has("lower") || a.has("put"))) {
    // "move the wall" (which way?), "put the wall in the front right corner": the planned task
    const auto sel = parse_selection(a);
    bool planned = false;
    for (const auto& t : ctx.plan_tasks) planned = planned || (sel.value("by", "") == "task" && t.op == sel.value("task", ""));
    bool support_named = false;
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kPronoun) continue;
      const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
      if (!index.is_movable_type(t) && m.names.size() == 1 && default_support(ctx, sel) != m.names[0])
        support_named = true;  // "move the wall to Table 3" is a new place
    }
    if (planned && !support_named) return parse_refinement(a, find_anchor(a) ? "ALIGN" : "MOVE");
  }
  if (task != "" && task != "PLACE" && (a.has_raw("same") || a.has("again")) && (a.has_raw("same") || !creation)) {
    // "build the same wall again": the last one of its kind, as it was asked for
    bool numbers = false;  // only when it is no longer planned (after an undo or a fresh start)
    for (const auto& w : a.w()) numbers = numbers || w.is_num;
    for (const auto& t : ctx.plan_tasks) numbers = numbers || t.op == task;
    for (auto h = ctx.history.rbegin(); h != ctx.history.rend() && !numbers; ++h) {
      if (h->status != "ok" || !h->primitives.is_array()) continue;
      for (auto p = h->primitives.rbegin(); p != h->primitives.rend(); ++p) {
        if (p->is_object() && p->value("op", "") == task) return program(nlohmann::json::array({*p}), 0.8);
      }
    }
  }
  if (task == "LINEAR" && !ctx.plan_tasks.empty() && ctx.plan_tasks.back().op == "WALL" &&
      (a.has_seq("on top") || a.has_raw("another") || a.has("more"))) {
    // "now another row on top of that one": a course more on the planned wall
    if (auto r = parse_task_change(a, "WALL")) return *r;
  }
  if (auto r = take_off_top(a)) return *r;
  if (!task.empty() && task != "PLACE" && (creation || ref.empty())) return parse_task(a, task);
  if (!task.empty() && task != "PLACE" && !ref.empty()) {
    // "move the wall …" changes the planned wall; "put the lumber end to end along …" is new.
    const auto sel = parse_selection(a);
    // (with nothing planned yet there is nothing to move: "put the blocks in line, 2 cm gap")
    if (sel.value("by", "") != "task" && (has_place_location(a) || ctx.plan_tasks.empty())) {
      bool movable = false;
      for (const auto& m : a.mentions) {
        if (m.kind != Mention::Kind::kPronoun &&
            index.is_movable_type(!m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0])))
          movable = true;
      }
      if (movable) return parse_task(a, task);
    }
    return parse_refinement(a, ref);
  }
  if (task == "PLACE" && ref == "MOVE" && !creation) {
    // "move the bricks on Table 2 to the left by 2 cm": "on Table 2" says which bricks
    bool relation_only = true, any = false;
    for (std::size_t k = 0; k < a.mentions.size(); ++k) {
      const auto& m = a.mentions[k];
      if (m.kind == Mention::Kind::kPronoun) continue;
      const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
      if (index.is_movable_type(t)) continue;
      any = true;
      const bool after_movable = k > 0 && a.mentions[k - 1].end + 1 == m.begin &&
                                 (a.at(m.begin - 1) == "on" || a.at(m.begin - 1) == "in" || a.at(m.begin - 1) == "at");
      bool planned_there = false;  // the plan already has objects on that support
      for (const auto& t : ctx.plan_tasks) planned_there = planned_there || (m.names.size() == 1 && t.target == m.names[0]);
      if (!after_movable || !planned_there) relation_only = false;
    }
    const bool magnitude = find_amount(a).has_value() || !find_lengths(a.w()).empty();
    if (any && relation_only && magnitude) return parse_refinement(a, "MOVE");
  }
  if (ref == "MOVE" && !creation && (a.has_seq("closer together") || a.has_seq("further apart") ||
                                     a.has_seq("farther apart") || a.has_seq("spread out") ||
                                     a.has_seq("spread them out") || a.has_seq("more space") ||
                                     a.has_seq("less space") || a.has_seq("tighter together"))) {
    return clarify("How far apart should they be, centre to centre?", {"10 cm apart", "20 cm apart", "30 cm apart"});
  }
  if (task == "PLACE" && ref == "MOVE" && !creation && !ctx.plan_tasks.empty()) {
    // "move it 10 cm closer to table 2", "8 cm left relative to table 2": a shift, not a new place
    bool goal_only = false, other_place = false;
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing) continue;
      const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
      if (index.is_movable_type(t)) continue;
      (names_goal_or_frame(a, m) ? goal_only : other_place) = true;
    }
    if (goal_only && !other_place) return parse_refinement(a, "MOVE");
  }
  if (task == "PLACE" && has_place_location(a)) {
    // "move it to the middle of the table" with nothing new to pick is an alignment.
    bool new_objects = false;
    for (const auto& m : a.mentions) {
      if (m.kind != Mention::Kind::kPronoun && index.is_movable_type(
              !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0])))
        new_objects = true;
    }
    const auto an = find_anchor(a);
    if (!new_objects && an && !ctx.plan_tasks.empty() && !creation &&
        (an->anchor == "center" || an->anchor.find("_edge") != std::string::npos))
      return parse_refinement(a, "ALIGN");
    return parse_task(a, "PLACE");
  }
  if (task == "PLACE" && unplanned_at_edge(a)) return parse_task(a, "PLACE");
  if (task == "PLACE" && ref == "MOVE" && ctx.plan_tasks.empty() && names_objects(a) &&
      !edge_relation_direction(a).along.empty())
    return parse_task(a, "LINEAR");  // "set the blue, white and purple ones along the right edge, 5 cm apart"
  if (!ref.empty()) return parse_refinement(a, ref);
  if (task == "PLACE" && a.has("move") && !creation) {
    // "move it" with nothing new named: a change of the plan that lacks a direction.
    bool movable = false;
    for (const auto& m : a.mentions) {
      if (m.kind != Mention::Kind::kPronoun && m.kind != Mention::Kind::kMissing) movable = true;
    }
    if (!movable) return parse_refinement(a, "MOVE");
  }
  if (task == "PLACE") return parse_task(a, "PLACE");
  if (task.empty() && ref.empty() && has_place_location(a) && has_own_movable(a) &&
      (!ctx.history.empty() || !a.has_raw("?"))) {
    // "and brick 3 on top of that", "and then the blue one on top of it": the verb of the turn
    // before carries over; "the black block: 12 cm in front of the grey one" says it without one
    return parse_task(a, "PLACE");
  }
  if (task.empty() && ref.empty() && has_own_movable(a) && says_wall_size(a)) {
    return parse_task(a, "WALL");  // "three long, one high, yellow bricks, work table": a wall's size says it
  }
  return reject(kNotATask);
}

// The analysed words: refusals, undo, corrections, questions, then readings of one shape each,
// before the task or change is routed.
Interpretation read_analysed(std::string_view text, const Context& ctx, const SceneIndex& index,
                             const Answer& answer) {
  Analysis a = make_analysis(text, index, ctx);
  a.answer = answer;
  if (auto r = check_words(a)) return reject(*r);
  if (a.size() == 0) return reject(kNotATask);
  if (auto r = reverse_last_order(a)) return *r;
  if (auto u = parse_undo_reset(a)) return *u;
  if (auto c = parse_correction(a)) return *c;
  if (auto q = read_query(a)) return *q;
  if (auto far = beyond_reach(a)) return *far;  // "on the floor 3 m behind the robot"
  if (auto c = curves_and_steps(a)) return *c;
  if (auto m = build_from_model(a)) return *m;
  if (auto c = points_at_nothing(a)) return *c;
  if (auto c = one_on_each(a)) return *c;
  if (auto c = another_continue(a)) return *c;
  if (auto c = another_place(a)) return *c;
  if (auto c = move_standing_wall(a)) return *c;
  if (auto c = continue_standing(a)) return *c;
  if (auto c = unresolved_pointing(a)) return *c;
  if (auto c = repeat_with_nothing_before(a)) return *c;
  if (auto c = repeat_on_another_surface(a)) return *c;
  if (auto c = repeat_beside_last(a)) return *c;
  if (auto pr = placed_reference(text, ctx, index)) {
    // "…, then a grey one on top of the last one": read with a stand-in, then pointed there
    if (!pr->question.empty()) return clarify(pr->question, {"the first one", "the middle one", "the last one"});
    return apply_placed(interpret_core(pr->text, ctx, index, answer), *pr, index);
  }
  if (auto c = on_top_of_last(a)) return *c;
  if (auto c = two_colour_pattern(a)) return *c;
  if (auto c = swap_places(a)) return *c;
  if (auto c = take_back_last(a)) return *c;
  if (auto c = remove_one_planned(a)) return *c;
  if (auto c = extreme_of_planned(a)) return *c;
  if (auto t = terse_tower(a)) return *t;
  return route_task_or_change(a, ctx, index, answer);
}

Interpretation interpret_core(std::string_view text, const Context& ctx, const SceneIndex& index,
                              const Answer& answer) {
  if (auto said = standing_reference(text, index)) return interpret_core(*said, ctx, index, answer);
  if (auto said = tower_as_object(text, ctx, index)) return interpret_core(*said, ctx, index, answer);
  if (auto rest = rest_as_count(text, ctx, index)) {
    Interpretation r = interpret_core(rest->text, ctx, index, answer);
    leave_out(r, rest->exclude, index, rest->text);
    return r;
  }
  if (auto all = standing_as_all(text, ctx, index)) return interpret_core(*all, ctx, index, answer);
  if (auto by = colours_by_initial(text, index)) {
    // "the blocks whose colours start with b": the blue, black and brown blocks
    if (!by->none_with.empty())
      return refuse("No " + by->noun + " here have a colour that starts with " + by->none_with + ".");
    return interpret_core(by->text, ctx, index, answer);
  }
  if (auto all = everything_on_support(text, index)) return interpret_core(*all, ctx, index, answer);
  if (auto n = names_planned_course(text, ctx) ? std::nullopt : count_exceptions(text, index)) {
    // "all but two of the bricks", "half the cubes": read again with the exact count
    if (!n->question.empty()) return clarify(n->question, n->choices);
    Interpretation r = interpret_core(n->text, ctx, index, answer);
    add_exclusions(r, n->exclude, index);
    return r;
  }
  if (auto n = left_alone(text, index)) {
    // "…, leave the red one where it is": read without it, the red one left out
    Interpretation r = interpret_core(n->text, ctx, index, answer);
    leave_out(r, n->exclude, index, n->text);
    return r;
  }
  return read_analysed(text, ctx, index, answer);
}

// The program must pass the same validation as any other backend's.
Interpretation validated(Interpretation r, const scene::Scene& scene) {
  if (r.kind != Interpretation::Kind::kProgram) return r;
  Diagnostics diag;
  if (!primitives::parse_program(r.primitives, scene, diag)) {
    Interpretation bad;
    bad.kind = Interpretation::Kind::kReject;
    bad.message = unreadable_message(diag);
    bad.confidence = 0.2;
    return bad;
  }
  return r;
}

// ---- several clauses in one utterance --------------------------------------------------
// "build a wall on Table 2 and then move it 10 cm to the right", "stack three bricks, then
// turn them 45 degrees": the later clauses that change what the earlier ones planned (or plan
// something new with objects of their own) are interpreted one after the other, each in the
// context the earlier ones leave; the programs are joined. A clause that only adds detail
// ("Place 5 beams on the table. Line them up parallel") stays with the one before it.

bool is_clause_verb(const std::string& tok) {
  // "…, centred on the high table", "…, aligned with the edge": a participle describes the
  // clause before; only the imperative starts a new one
  if (tok.size() > 4 && tok.substr(tok.size() - 2) == "ed" && tok != "need") return false;
  const std::string c = canonical(tok);
  return c == "move" || c == "rotate" || c == "align" || c == "center" || c == "raise" || c == "lower" ||
         c == "undo" || c == "put" || c == "pick" || c == "build" || tok == "stack" || tok == "line" ||
         tok == "go" || tok == "flip" || tok == "stick" || c == "reset";
}

bool is_clause_filler(const std::string& tok) {
  return tok == "then" || tok == "also" || tok == "please" || tok == "now" || tok == "finally" ||
         tok == "afterwards" || tok == "next" || tok == "lastly" || tok == "and" || tok == "," ||
         tok == "after" || tok == "that" || tok == "can" || tok == "could" || tok == "you" ||
         tok == "kindly" || tok == "just" || tok == "pls" || tok == "plz";
}

std::string join_tokens(const std::vector<std::string>& toks, std::size_t b, std::size_t e) {
  std::string out;
  for (std::size_t i = b; i < e; ++i) {
    if (!out.empty()) out += ' ';
    out += toks[i];
  }
  return out;
}

// Token ranges of candidate clauses: split before "then", after ". ; !" and before "and"/","
// that lead (through filler words) to a verb.
std::vector<std::pair<std::size_t, std::size_t>> clause_ranges(const std::vector<std::string>& toks) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  std::size_t start = 0;
  auto cut = [&](std::size_t at, std::size_t next) {
    if (at > start) out.push_back({start, at});
    start = next;
  };
  for (std::size_t i = 0; i < toks.size(); ++i) {
    const std::string& t = toks[i];
    if (t == "." || t == ";" || t == "!") {
      cut(i, i + 1);
      continue;
    }
    const bool then = t == "then" || t == "afterwards" || t == "finally" || t == "lastly" ||
                      (t == "after" && i + 1 < toks.size() && toks[i + 1] == "that");
    if (then || t == "and" || t == ",") {
      std::size_t j = i;
      while (j < toks.size() && is_clause_filler(toks[j])) ++j;
      bool any_then = false;
      for (std::size_t k = i; k < j; ++k) any_then = any_then || toks[k] == "then" || toks[k] == "afterwards" ||
                                                     toks[k] == "finally" || toks[k] == "lastly" || toks[k] == "after";
      bool head_verb = false;  // "please, put …" has no clause before the comma
      for (std::size_t k = start; k < i; ++k) {
        const std::string c = canonical(toks[k]);
        head_verb = head_verb || is_clause_verb(toks[k]) || c == "wall" || c == "grid" || c == "stack" ||
                    c == "line" || c == "row";
      }
      // "…, and how many are left?": a question after a task is a clause of its own
      const bool question = j < toks.size() && j > i && (toks[j] == "how" || toks[j] == "what" || toks[j] == "which" ||
                                                          toks[j] == "where" || toks[j] == "tell");
      // "clear of the wall" is a place, no verb
      const bool verb = j < toks.size() && (is_clause_verb(toks[j]) || question) &&
                        !(toks[j] == "clear" && j + 1 < toks.size() && (toks[j + 1] == "of" || toks[j + 1] == "from"));
      // "then" ends a clause said without a verb too ("two studs at the left end, then …"), but
      // "… left on the cart after that?" ends with it: nothing but a question mark follows
      bool words_after = false;
      for (std::size_t k = j; k < toks.size(); ++k) words_after = words_after || (toks[k] != "?" && toks[k] != "!");
      if ((head_verb || any_then) && j < toks.size() && (verb || (any_then && j > i && words_after))) {
        cut(i, j);
        i = j - 1;
      }
    }
  }
  if (start < toks.size()) out.push_back({start, toks.size()});
  return out;
}

bool has_own_movable(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing) continue;
    // "3 bricks per layer" counts, it does not name what to pick
    if (a.at(m.end) == "per" || a.at(m.end) == "each" || a.at(m.end) == "every") continue;
    const std::string t = !m.type.empty() ? m.type : a.index->type_of(m.names.empty() ? "" : m.names[0]);
    if (a.index->is_movable_type(t)) return true;
  }
  return false;
}

// True when a later clause stands on its own: a change of what is planned, an undo, or a new
// task with objects of its own.
bool independent_clause(const std::string& text, const Context& ctx, const SceneIndex& index) {
  Analysis a = make_analysis(text, index, ctx);
  if (a.size() == 0) return false;
  if (parse_undo_reset(a)) return true;
  if (only_qualifies_an_edge(a)) return false;  // "…, flush with the front edge, …"
  if (repeats_on_a_surface(a) && !has_own_movable(a)) return true;  // "…, then the same again on bench 2"
  if (asks_a_question(a)) return true;  // "…, how tall will it be?"
  const std::string ref = detect_refinement(a);
  const std::string task = detect_task(a);
  const bool creation = is_creation(a);
  const bool own = has_own_movable(a);
  if (ref == "ROTATE" && !creation) return true;
  if ((ref == "MOVE" || ref == "ALIGN") && !creation && !(own && has_place_location(a))) {
    // "put it on Table 2" adds the place of what the clause before picked.
    if (has_place_location(a) && !own && ref == "ALIGN" && !a.has("align") && !a.has("center")) return false;
    return true;
  }
  bool pronoun = false, place_pronoun = false;  // "it" as what to move / as where ("on it")
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kPronoun) continue;
    if (pronoun_in_place_role(a, m)) place_pronoun = true;
    else pronoun = true;
  }
  if (!task.empty() && own && !pronoun && (creation || has_place_location(a) || place_pronoun)) {
    // "pick up brick 1 and put it on Table 2": the pronoun's clause belongs to the first.
    return true;
  }
  // "…, then add the two blue blocks to the column": objects of its own on a standing structure
  if (own && !pronoun) {
    const auto c = continue_standing(a);
    if (c && c->kind == Interpretation::Kind::kProgram) return true;
  }
  // "…, then two noggins at the right end": objects of its own and a place of its own
  if (own && !pronoun && find_anchor(a) && ref.empty()) return true;
  // "wall 3 long 2 high on bench 1. posts on bench 2.": objects and a surface, the verb unsaid
  if (own && !pronoun && task.empty() && ref.empty() && has_place_location(a)) return true;
  return false;
}

// The context the next clause sees: the earlier clauses' programs as accepted turns.
void add_clause_turn(Context& ctx, const std::string& said, const nlohmann::json& prog) {
  PastTurn t;
  t.said = said;
  t.status = "ok";
  t.primitives = prog;
  ctx.history.push_back(t);
  for (const auto& p : prog) {
    const std::string op = p.value("op", "");
    if (op == "RESET") ctx.plan_tasks.clear();
    if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "PLACE" || op == "ARC" || op == "STEPPED") {
      PlannedTask pt{op, p.value("source", ""), p.value("target", p.value("on_top_of", p.value("next_to", ""))), {}, true};
      if (p.contains("objects") && p["objects"].is_array()) {
        for (const auto& n : p["objects"]) pt.objects.push_back(n.get<std::string>());
      }
      ctx.plan_tasks.push_back(pt);
    }
    // "move the red block to the left edge, then put the blue one on it": the objects a clause
    // moves are what a pronoun of the next clause points at
    const auto sel = p.find("selection");
    if ((op == "ALIGN" || op == "MOVE" || op == "ROTATE") && sel != p.end() && sel->is_object() &&
        sel->value("by", "") == "objects" && sel->contains("objects") && (*sel)["objects"].is_array()) {
      PlannedTask pt{"PLACE", "", "", {}, true};
      for (const auto& n : (*sel)["objects"]) pt.objects.push_back(n.get<std::string>());
      if (!pt.objects.empty()) ctx.plan_tasks.push_back(pt);
    }
  }
}

Interpretation interpret_clauses(std::string_view text, const Context& ctx, const SceneIndex& index,
                                 const Answer& answer);

// "put a brick on each red block", "one block on top of every brick": the same placement once
// for each of the objects named after "each"/"every", one after the other.
std::optional<Interpretation> interpret_each(std::string_view text, const Context& ctx, const SceneIndex& index,
                                             const Answer& answer) {
  const Analysis a = make_analysis(text, index, ctx);
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kType || m.names.size() < 2 || m.names.size() > 8 || m.begin == 0) continue;
    if (a.raw(m.begin) != "each" && a.raw(m.begin) != "every") continue;
    const std::string& pv = a.at(m.begin - 1);
    const bool place = pv == "on" || pv == "onto" || pv == "atop" || pv == "beside" ||
                       (pv == "of" && m.begin >= 2 && a.at(m.begin - 2) == "top") ||
                       (pv == "to" && m.begin >= 2 && a.at(m.begin - 2) == "next");
    if (!place) continue;
    // what goes there: one object ("a brick", "one block") named before
    bool single = false;
    for (const auto& o : a.mentions) {
      if (o.end <= m.begin && o.kind == Mention::Kind::kType && o.count == 1 && index.is_movable_type(o.type))
        single = true;
    }
    if (!single) return std::nullopt;
    Context cur = ctx;
    nlohmann::json prog = nlohmann::json::array();
    double conf = 1.0;
    for (const auto& name : m.names) {
      std::string clause;
      for (std::size_t i = 0; i < a.size(); ++i) {
        if (i >= m.begin && i < m.end) {
          if (i == m.begin) clause += (clause.empty() ? "" : " ") + name;
          continue;
        }
        clause += (clause.empty() ? "" : " ") + a.raw(i);
      }
      Interpretation r = validated(interpret_clauses(clause, cur, index, answer), *ctx.scene);
      if (r.kind != Interpretation::Kind::kProgram) return r;
      for (const auto& p : r.primitives) prog.push_back(p);
      conf = std::min(conf, r.confidence);
      add_clause_turn(cur, clause, r.primitives);
    }
    if (prog.size() > 8) return reject("That is more than 8 steps at once. Please give me the first few, then the rest.");
    return validated(program(prog, conf - 0.05), *ctx.scene);
  }
  return std::nullopt;
}

// "Go to the supply cart. Pick up a brick. …": a clause that only goes somewhere says where the
// next pick comes from. The words again without it (and with "from X" in the next pick), or
// nothing when no clause only goes somewhere.
std::optional<std::string> without_navigation(std::string_view text, const Context& ctx, const SceneIndex& index) {
  const auto toks = split_tokens(text);
  const auto ranges = clause_ranges(toks);
  std::string out, from;
  bool dropped = false;
  for (const auto& [b, e] : ranges) {
    std::size_t v = b;
    while (v < e && is_clause_filler(toks[v])) ++v;
    const bool go = v < e && (toks[v] == "go" || toks[v] == "walk" || toks[v] == "head" || toks[v] == "drive" ||
                              toks[v] == "come" || toks[v] == "navigate");
    const std::string clause = join_tokens(toks, b, e);
    if (go) {
      const Analysis a = make_analysis(clause, index, ctx);
      std::string support;
      for (const auto& m : a.mentions) {
        if (m.kind == Mention::Kind::kObject && m.names.size() == 1 && !index.is_movable_type(index.type_of(m.names[0])))
          support = m.names[0];
      }
      // "go to the tower and take off the top one": going to a structure names no supply
      const bool structure = a.has("stack") || a.has("wall") || a.has("row") || a.has_raw("tower") || a.has_raw("pile");
      if ((!support.empty() || structure) && !has_own_movable(a)) {
        from = support;
        dropped = true;
        continue;
      }
    }
    std::string c = clause;
    if (!from.empty() && (c.find("pick") != std::string::npos || c.find("take") != std::string::npos ||
                          c.find("grab") != std::string::npos) && c.find(" from ") == std::string::npos) {
      c += " from " + from;
      from.clear();
    }
    out += (out.empty() ? "" : " . ") + c;
  }
  if (!dropped || out.empty()) return std::nullopt;
  return out;
}

// "put the green block on the yellow one and the red blocks on Table 2": the verb of the
// first clause carries over to a second object-and-place after "and".
void split_shared_verb(std::vector<std::string>& clauses, const Context& ctx, const SceneIndex& index) {
  for (std::size_t c = 0; c < clauses.size(); ++c) {
    const auto ct = split_tokens(clauses[c]);
    for (std::size_t k = 1; k + 2 < ct.size(); ++k) {
      if (ct[k] != "and" && !(ct[k] == "," && k + 1 < ct.size() && ct[k + 1] != "and")) continue;
      std::size_t t0 = k + 1;
      if (ct[k] == "," && t0 < ct.size() && ct[t0] == "and") ++t0;
      bool verb_in_tail = false;
      for (std::size_t q = t0; q < ct.size(); ++q) verb_in_tail = verb_in_tail || is_clause_verb(ct[q]);
      if (verb_in_tail) continue;
      std::string verb;
      for (std::size_t q = 0; q < k && verb.empty(); ++q) {
        const std::string cv = canonical(ct[q]);
        if (cv == "put" || cv == "move" || ct[q] == "stack") verb = ct[q];
      }
      const std::string head = join_tokens(ct, 0, k);
      if (verb.empty()) {
        // "a wall of 3 on bench 2, 2 courses high, and 2 planks on bench 1": after a structure
        // said without a verb, objects and a place of their own are put there
        const std::string op = detect_task(make_analysis(head, index, ctx));
        if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK") verb = "put";
      }
      if (verb.empty()) continue;
      const std::string tail = verb + " " + join_tokens(ct, t0, ct.size());
      Analysis ha = make_analysis(head, index, ctx);
      Analysis ta = make_analysis(tail, index, ctx);
      bool tail_place_pronoun = false;
      for (const auto& m : ta.mentions) {
        if (m.kind == Mention::Kind::kPronoun && pronoun_in_place_role(ta, m)) tail_place_pronoun = true;
      }
      if (!has_place_location(ha) || !has_own_movable(ha) || !(has_place_location(ta) || tail_place_pronoun) ||
          !has_own_movable(ta))
        continue;
      // the tail must start with the objects ("the red blocks on …"), not a place ("and on Table 2")
      bool starts_with_object = false;
      for (const auto& m : ta.mentions) {
        if (m.begin <= 2 && m.kind != Mention::Kind::kPronoun) {
          const std::string t = !m.type.empty() ? m.type : index.type_of(m.names.empty() ? "" : m.names[0]);
          starts_with_object = index.is_movable_type(t);
        }
      }
      if (!starts_with_object) continue;
      clauses[c] = head;
      clauses.insert(clauses.begin() + static_cast<long>(c) + 1, tail);
      break;
    }
  }
}

// "build a stack of 3 bricks and a second stack next to it", "make a stack of two beams and a
// row of three beams on the table": a second structure after "and" shares the verb (and the
// place named at the end).
bool split_structures(std::vector<std::string>& clauses, const Context& ctx, const SceneIndex& index) {
  bool structures_split = false;
  for (std::size_t c = 0; c < clauses.size() && !structures_split; ++c) {
    const auto ct = split_tokens(clauses[c]);
    auto structure_noun = [](const std::string& t) {
      const std::string cv = canonical(t);
      return cv == "wall" || cv == "grid" || cv == "stack" || cv == "row" || cv == "line" || t == "tower" ||
             t == "towers" || t == "pile" || t == "stacks" || t == "walls" || t == "rows";
    };
    std::size_t first_noun = ct.size();
    std::string verb;
    for (std::size_t q = 0; q < ct.size(); ++q) {
      if (verb.empty() && (canonical(ct[q]) == "build" || canonical(ct[q]) == "put")) verb = ct[q];
      if (first_noun == ct.size() && structure_noun(ct[q]) && q > 0 &&
          (ct[q - 1] == "a" || ct[q - 1] == "an" || ct[q - 1] == "the" || ct[q - 1] == "one")) first_noun = q;
    }
    if (verb.empty() || first_noun == ct.size()) continue;
    for (std::size_t k = first_noun + 1; k + 2 < ct.size(); ++k) {
      if (ct[k] != "and") continue;
      std::size_t j = k + 1;
      while (j < ct.size() && (ct[j] == "a" || ct[j] == "an" || ct[j] == "another" || ct[j] == "second" ||
                               ct[j] == "one" || ct[j] == "more" || ct[j] == "other" || ct[j] == "then" ||
                               ct[j] == "also"))
        ++j;
      if (j == k + 1 || j >= ct.size() || !structure_noun(ct[j])) continue;
      // the place at the end ("on the assembly table") belongs to both when the first has none
      std::string head = join_tokens(ct, 0, k);
      const std::string tail = verb + " a " + join_tokens(ct, j, ct.size());
      Analysis ha = make_analysis(head, index, ctx);
      Analysis ta = make_analysis(tail, index, ctx);
      if (!has_place_location(ha) && has_place_location(ta)) {
        for (std::size_t q = j; q + 1 < ct.size(); ++q) {
          const std::string cv = canonical(ct[q]);
          if (cv == "on" || cv == "onto") {
            head += " " + join_tokens(ct, q, ct.size());
            break;
          }
        }
      }
      clauses[c] = head;
      clauses.insert(clauses.begin() + static_cast<long>(c) + 1, tail);
      structures_split = true;
      break;
    }
  }
  return structures_split;
}

// Two structures on one table, neither given a place: side by side, left and right half.
void side_by_side(nlohmann::json& prog) {
  // two structures on one table, neither given a place: side by side, left and right half
  for (std::size_t k = 0; k + 1 < prog.size(); ++k) {
    auto& p = prog[k];
    auto& q = prog[k + 1];
    auto structure = [](const nlohmann::json& x) {
      const std::string op = x.value("op", "");
      return op == "WALL" || op == "GRID" || op == "STACK";
    };
    if (!structure(p) || !structure(q) || p.value("target", "") != q.value("target", "")) continue;
    if (p.value("op", "") == "LINEAR" || q.value("op", "") == "LINEAR") continue;  // a row has its own start
    if (p.value("anchor", "center") != "center" || q.value("anchor", "center") != "center") continue;
    p["anchor"] = "left_side";
    q["anchor"] = "right_side";
  }
}

// "a paver in each corner of table 2": one clause for each of the four corners, in turn.
std::vector<std::string> with_corners_spelled_out(const std::vector<std::string>& clauses) {
  static const char* const kEach[] = {"each corner", "every corner", "all four corners", "all 4 corners",
                                      "all the corners", "each of the corners", "each of the four corners"};
  static const char* const kCorners[] = {"the front left corner", "the front right corner", "the back left corner",
                                         "the back right corner"};
  std::vector<std::string> out;
  for (const auto& c : clauses) {
    std::string low = c;
    for (auto& ch : low) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    std::size_t at = std::string::npos, len = 0;
    for (const char* e : kEach) {
      const std::size_t k = low.find(e);
      if (k != std::string::npos) at = k, len = std::string(e).size();
      if (k != std::string::npos) break;
    }
    if (at == std::string::npos || out.size() + 4 > 8) {
      out.push_back(c);
      continue;
    }
    for (const char* corner : kCorners) out.push_back(c.substr(0, at) + corner + c.substr(at + len));
  }
  return out;
}

// "add one more course", "another layer on top", "2 more courses": more of what was just built.
bool adds_courses(const std::string& clause, const SceneIndex& index, const Context& ctx) {
  const Analysis a = make_analysis(clause, index, ctx);
  return a.has_seq("another layer") || a.has_seq("more layer") || a.has_seq("extra layer") ||
         a.has_seq("additional layer");
}

// "Hi!", "Thanks!": greetings around the request say nothing to plan.
bool greeting_only(const std::vector<std::string>& toks, std::pair<std::size_t, std::size_t> range) {
  bool filler = true;
  for (std::size_t q = range.first; q < range.second; ++q) {
    static const char* const kGreeting[] = {"hi", "hello", "hey", "thanks", "thank", "you", "please", "ok", "okay",
                                            "great", "cheers", "robot", "there", "so", "alright", "good", "well",
                                            "pls", "thx", "morning", "much", "a", "lot", "mortar", ",", "!", ".",
                                            "right", "now", "yes", "yeah", "sure", "cool", "lovely", "brilliant",
                                            "then", "next", "first"};
    bool g = false;
    for (const char* w : kGreeting) g = g || toks[q] == w;
    filler = filler && g;
  }
  return filler;
}

// The turn cut into the clauses that are steps of their own; words that only qualify the clause
// before (or a bare "pick …" before its task) are glued back onto it.
std::vector<std::string> clauses_of(std::string_view text, bool numbered_steps, const Context& ctx,
                                    const SceneIndex& index) {
  const auto toks = split_tokens(text);
  const auto ranges = clause_ranges(toks);
  std::vector<std::string> clauses;
  for (std::size_t k = 0; k < ranges.size(); ++k) {
    const std::string said = join_tokens(toks, ranges[k].first, ranges[k].second);
    std::string c = clauses.empty() ? said : with_verb_and_place_of_before(said, clauses.back());
    if (!clauses.empty() && c == said) c = with_verb_of_before(said, clauses.back(), index, ctx);
    const bool filler = greeting_only(toks, ranges[k]);
    if (filler && ranges.size() > 1) continue;
    bool pick_only = false;  // "pick bricks from Table 1 and build a wall …" is one task
    if (!clauses.empty()) {
      Analysis prev = make_analysis(clauses.back(), index, ctx);
      // "take the tiles to the back left corner, then …" says where they go
      pick_only = prev.has("pick") && !has_place_location(prev) && !find_anchor(prev) &&
                  (detect_task(prev).empty() || detect_task(prev) == "PLACE") && detect_refinement(prev).empty();
    }
    // a numbered step that names a structure and its place is a step of its own
    bool own_step = false;
    if (numbered_steps) {
      const Analysis step = make_analysis(c, index, ctx);
      own_step = !detect_task(step).empty() && has_place_location(step);
    }
    // "…, then put a grey one on the last one": builds on the clause before, as a step of its own
    // "…, then add one more course to it": a change of the structure the clause before built
    const bool builds_on = !clauses.empty() && (names_placed_reference(c) || adds_courses(c, index, ctx));
    if (clauses.empty() || pick_only || !(own_step || builds_on || independent_clause(c, ctx, index))) {
      // glue it back with the words between the clauses
      const std::size_t from = k == 0 ? 0 : ranges[k - 1].second;
      if (clauses.empty()) clauses.push_back(join_tokens(toks, 0, ranges[k].second));
      else clauses.back() += " " + join_tokens(toks, from, ranges[k].second);
    } else {
      clauses.push_back(c);
    }
  }
  return clauses;
}

// Each clause read in the context the clauses before it leave; all or none.
Interpretation run_clauses(const std::vector<std::string>& clauses, std::string_view text, const Context& ctx,
                           const SceneIndex& index, const Answer& answer, bool structures_split) {
  Context cur = ctx;
  nlohmann::json prog = nlohmann::json::array();
  std::vector<std::size_t> sizes;  // how many primitives each clause added
  double conf = 1.0;
  for (std::size_t k = 0; k < clauses.size(); ++k) {
    const std::string c = k == 0 ? clauses[k] : with_surface_of_before(clauses[k], prog, index, cur);
    Interpretation r = validated(interpret_core(c, cur, index, answer), *ctx.scene);
    if (r.kind == Interpretation::Kind::kClarify) {
      // "four bricks in a line, flush with the back edge of the staging table": the clause lacks
      // what the sentence says elsewhere, so the words read as one may need no question.
      Interpretation whole = validated(interpret_core(text, ctx, index, answer), *ctx.scene);
      if (whole.kind == Interpretation::Kind::kProgram) return whole;
      // "I'd like the bricks lined up. Put six in a line on the staging table.": a wish the next
      // clause states again in full is no step of its own.
      if (k + 1 < clauses.size() && prog.empty()) {
        const Analysis here = make_analysis(c, index, cur), next = make_analysis(clauses[k + 1], index, cur);
        const std::string op = detect_task(here);
        if (!op.empty() && op == detect_task(next)) continue;
      }
    }
    if (r.kind != Interpretation::Kind::kProgram) return r;
    nlohmann::json own = r.primitives;
    if (k > 0 && !sizes.empty() && own.size() > 1 && own[0].value("op", "") == "UNDO" && own[0].value("steps", 1) == 1) {
      // "…, then add one more course to it": the clause changes the task the clause before
      // made in this same turn, so that task is replaced, not a step of an earlier turn undone
      for (std::size_t q = 0; q < sizes.back(); ++q) prog.erase(prog.end() - 1);
      sizes.pop_back();
      own.erase(own.begin());
    }
    for (const auto& p : own) prog.push_back(p);
    sizes.push_back(own.size());
    conf = std::min(conf, r.confidence);
    add_clause_turn(cur, c, r.primitives);
  }
  if (prog.size() > 8) {
    return reject("That is more than 8 steps at once. Please give me the first few, then the rest.");
  }
  if (structures_split) side_by_side(prog);
  in_workable_order(prog);
  return validated(program(prog, conf - 0.05), *ctx.scene);
}

Interpretation interpret_clauses(std::string_view typed, const Context& ctx, const SceneIndex& index,
                                 const Answer& answer) {
  if (!answer.active) {
    if (auto m = only_left_alone(typed, index)) return reject(*m);
    if (auto q = hands_to_a_person(typed, index, ctx)) return *q;
  }
  const std::string topic = with_topic_in_place(typed).value_or(
      them_all_as_kind(typed, index, ctx).value_or(std::string(typed)));
  const std::string spelled = without_statements(without_shorthand(topic));
  const std::string_view said = spelled;
  const std::string plain = terse_pairs(said, index, ctx).value_or(plain_request(said, index, ctx));
  const std::string stepped = without_step_numbers(plain);
  const std::string_view text = stepped;
  if (auto r = interpret_each(text, ctx, index, answer)) return *r;
  if (auto t = without_navigation(text, ctx, index)) return interpret_clauses(*t, ctx, index, answer);
  if (const Analysis all = make_analysis(text, index, ctx); tells_one_tower_in_order(all)) {
    Interpretation whole = validated(interpret_core(text, ctx, index, answer), *ctx.scene);
    if (whole.kind == Interpretation::Kind::kProgram && uses_every_named_object(all, whole.primitives)) return whole;
  }
  std::vector<std::string> clauses = clauses_of(text, stepped != plain, ctx, index);
  split_shared_verb(clauses, ctx, index);
  const bool structures_split = split_structures(clauses, ctx, index);
  clauses = with_corners_spelled_out(clauses);
  if (clauses.size() <= 1) return validated(interpret_core(text, ctx, index, answer), *ctx.scene);
  return run_clauses(clauses, text, ctx, index, answer, structures_split);
}

}  // namespace
}  // namespace internal

std::optional<std::string> screen_user_text(std::string_view utterance, const scene::Scene& scene) {
  using namespace internal;
  if (auto r = check_raw_text(utterance)) return r;
  const SceneIndex index(scene);
  Context context;
  context.scene = &scene;
  return check_words(make_analysis(utterance, index, context));
}

namespace internal {

Interpretation interpret_draft(std::string_view utterance, const Context& context) {
  if (!context.scene) return reject("There is no scene loaded, so there is nothing to plan with.");
  if (auto r = check_raw_text(utterance)) return reject(*r);
  const SceneIndex index(*context.scene);

  // A reply to the question(s) asked just before.
  std::size_t chain = 0;
  while (chain < context.history.size() &&
         context.history[context.history.size() - 1 - chain].status == "needs_clarification")
    ++chain;
  if (chain > 0) {
    Analysis reply = make_analysis(utterance, index, context);
    if (auto r = check_words(reply)) return reject(*r);
    if (!is_answer_like(reply)) {
      // "pick up the green block" (where to?) - "put it on Table 3": one request in two turns
      bool pronoun = false;
      for (const auto& m : reply.mentions) pronoun = pronoun || m.kind == Mention::Kind::kPronoun;
      if (pronoun && !has_own_movable(reply)) {
        const PastTurn& first = context.history[context.history.size() - chain];
        Context before = context;
        before.history.resize(context.history.size() - chain);
        Interpretation r = interpret_clauses(first.said + " and " + std::string(utterance), before, index, Answer{});
        if (r.kind == Interpretation::Kind::kProgram) return r;
      }
    }
    if (is_answer_like(reply) || names_objects(reply)) {
      const PastTurn& last = context.history.back();
      const PastTurn& first = context.history[context.history.size() - chain];
      Context before = context;
      before.history.resize(context.history.size() - chain);
      if (names_objects(reply)) {
        // "we need a small tower" - "how many?" - "two cubes: the black one at the bottom and the
        // white one on it": the reply says which, so it is read with the request
        Interpretation alone = interpret_clauses(utterance, context, index, Answer{});
        if (alone.kind == Interpretation::Kind::kProgram) return alone;
        Interpretation r = interpret_clauses(first.said + " " + std::string(utterance), before, index, Answer{});
        if (r.kind == Interpretation::Kind::kProgram) return r;
      }
      Answer ans = read_answer(reply, last.message);
      // earlier replies in the chain add to the answer
      for (std::size_t k = context.history.size() - chain + 1; k < context.history.size(); ++k) {
        Analysis prev = make_analysis(context.history[k].said, index, context);
        Answer more = read_answer(prev, context.history[k - 1].message);
        for (const auto& n : more.names) ans.names.push_back(n);
        if (!ans.layers) ans.layers = more.layers;
        if (!ans.per_layer) ans.per_layer = more.per_layer;
        if (!ans.rows) ans.rows = more.rows, ans.columns = more.columns;
        if (!ans.count) ans.count = more.count;
        if (ans.unit.empty()) ans.unit = more.unit;
        if (ans.direction.empty()) ans.direction = more.direction;
        if (ans.type.empty()) ans.type = more.type;
      }
      Interpretation r = interpret_clauses(first.said, before, index, ans);
      if (r.kind == Interpretation::Kind::kProgram) {
        r.confidence = std::min(r.confidence, 0.9);
        return r;
      }
      if (r.kind == Interpretation::Kind::kClarify && r.message != last.message) return r;
      Interpretation alone = interpret_clauses(utterance, context, index, Answer{});
      if (alone.kind == Interpretation::Kind::kProgram) return alone;
      if (r.kind == Interpretation::Kind::kClarify) {
        r.message = "Sorry, I did not get that. " + r.message;
        return r;
      }
      return alone;
    }
  }
  {
    // Hostile or coordinate-giving words anywhere refuse the whole utterance.
    Analysis whole = make_analysis(utterance, index, context);
    if (auto r = check_words(whole)) return reject(*r);
  }
  return interpret_clauses(utterance, context, index, Answer{});
}

}  // namespace internal

// The fillers build JSON; it becomes the typed, validated program here, once, on the way out.
Interpretation BuiltinInterpreter::interpret(std::string_view utterance, const Context& context) {
  return internal::finish(internal::interpret_draft(utterance, context), context.scene);
}

}  // namespace mortar::interpret
