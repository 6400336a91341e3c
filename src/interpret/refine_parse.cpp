#include "refine_parse.hpp"

#include "fill_curves.hpp"
#include "refine_parts.hpp"
#include "refine_repeat.hpp"
#include "refine_units.hpp"
#include "task_parse.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

bool is_int(const Word& w) { return w.is_num && w.num >= 1 && w.num == std::floor(w.num); }

std::string opposite(const std::string& d) {
  static const std::pair<const char*, const char*> kPairs[] = {
      {"left", "right"}, {"forward", "backward"}, {"up", "down"}, {"north", "south"},
      {"east", "west"}, {"northeast", "southwest"}, {"northwest", "southeast"}};
  for (const auto& [x, y] : kPairs) {
    if (d == x) return y;
    if (d == y) return x;
  }
  return d;
}

// A reference frame named in the words: "robot", "world", an object's name, "table" for
// "the table" (resolved by the caller), or "".
struct FrameHit {
  std::string frame;
  bool negated = false;  // "not the robot"
};

std::string mention_frame(const Analysis& a, std::size_t i) {
  // the frame word at word i (robot / world / a support mention)
  if (a.at(i) == "robot") return "robot";
  if (a.at(i) == "world") return "world";
  for (const auto& m : a.mentions) {
    if (i >= m.begin && i < m.end && m.kind == Mention::Kind::kObject && m.names.size() == 1) return m.names[0];
    if (i >= m.begin && i < m.end && m.kind == Mention::Kind::kType && !a.index->is_movable_type(m.type))
      return "table";
  }
  if (a.at(i) == "table" || a.raw(i) == "tables") return "table";
  return "";
}

// All frames named: positive ones and those after "not".
std::vector<FrameHit> find_frames(const Analysis& a) {
  std::vector<FrameHit> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string f = mention_frame(a, i);
    if (f.empty()) continue;
    // Is this a frame use? "relative to X", "X's left", "X frame", "from X's point of view",
    // "in X coordinates", "not X", "X not Y", "as seen from X", "according to X", "with respect to X"
    bool use = false;
    bool neg = false;
    std::size_t b = i;
    while (b > 0 && (a.at(b - 1) == "the" || a.at(b - 1) == "to" || a.at(b - 1) == "of" ||
                     a.at(b - 1) == "from" || a.at(b - 1) == "in" || a.at(b - 1) == "seen" ||
                     a.at(b - 1) == "as" || a.at(b - 1) == "by" || a.at(b - 1) == "s")) {
      if (a.at(b - 1) == "to" && b >= 2 && (a.at(b - 2) == "relative" || a.at(b - 2) == "according")) use = true;
      if (a.at(b - 1) == "to" && b >= 2 && a.at(b - 2) == "respect") use = true;
      if (a.at(b - 1) == "from" && b >= 2 && a.at(b - 2) == "seen") use = true;
      if (a.at(b - 1) == "in" && (a.at(i + 1) == "frame" || a.w()[i].possessive)) use = true;
      --b;
    }
    if (b > 0 && a.at(b - 1) == "relative") use = true;
    if (b > 0 && (a.at(b - 1) == "not" || a.raw(b - 1) == "than")) use = true, neg = true;
    if (b > 1 && a.at(b - 1) == "of" && a.at(b - 2) == "instead") use = true, neg = true;
    if (a.w()[i].possessive) use = true;  // "the robot's left", "Table 2's frame"
    if (a.raw(i + 1) == "sees" || a.raw(i + 1) == "see" || a.raw(i + 1) == "looks") use = true;  // "as the robot sees it"
    if (a.at(i + 1) == "frame" || a.raw(i + 1) == "coordinates" || a.raw(i + 1) == "axes" ||
        a.raw(i + 1) == "view" || a.raw(i + 1) == "side")
      use = true;
    if (b > 0 && (a.at(b - 1) == "toward" || a.at(b - 1) == "away" || a.at(b - 1) == "closer" ||
                  a.at(b - 1) == "further"))
      use = false, neg = false;
    if (b > 1 && a.at(b - 1) == "from" && (a.at(b - 2) == "away" || a.at(b - 2) == "further")) use = false;
    if (b > 0 && a.at(b - 1) == "from" && a.at(i + 1) != "frame" && !a.w()[i].possessive && a.raw(b - 2) != "seen" &&
        !(b > 1 && a.at(b - 2) == "relative"))
      use = false;
    if (use) out.push_back({f, neg});
  }
  // "from the robot's point of view" is handled by the possessive; "robot frame" by frame.
  return out;
}

// A direction word (after the frame words are known): the direction and its word index.
struct DirHit {
  std::string direction;  // left … or "" when toward/away_from
  std::string toward;
  std::string away_from;
  std::size_t at = 0;
};

std::vector<DirHit> find_directions(const Analysis& a) {
  std::vector<DirHit> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    // "the left brick", "the block on the right": which object, not which way
    bool naming = i < a.in_mention.size() && a.in_mention[i];
    for (const auto& m : a.mentions) {
      if (m.kind != Mention::Kind::kPronoun && i >= m.begin && i < m.head) naming = true;
    }
    if (naming || side_names_part(a, i)) continue;
    const std::string& w = a.at(i);
    const std::string& next = a.at(i + 1);
    const std::string& prev = i > 0 ? a.at(i - 1) : a.at(a.size());
    auto target_after = [&](std::size_t k) -> std::string {
      while (k < a.size() && (a.at(k) == "the" || a.at(k) == "to" || a.at(k) == "from")) ++k;
      if (k >= a.size()) return "";
      if (a.at(k) == "robot") return "robot";
      if (a.raw(k) == "me" || a.raw(k) == "us" || a.raw(k) == "myself") return "me";
      for (const auto& m : a.mentions) {
        if (k == m.begin || (k >= m.begin && k <= m.head)) {
          if (m.kind == Mention::Kind::kObject && m.names.size() == 1) return m.names[0];
          if (m.kind == Mention::Kind::kType && m.names.size() == 1) return m.names[0];
          if (m.kind == Mention::Kind::kType || m.kind == Mention::Kind::kMissing) return "?" + m.missing + m.type;
        }
      }
      const std::string& t = a.at(k);
      if (t == "back" || a.raw(k) == "rear" || a.raw(k) == "far") return "=forward";
      if (t == "front" || a.raw(k) == "near") return "=backward";
      if (is_direction(t)) return "=" + t;
      return "";
    };
    if (w == "toward" || (w == "closer" && next == "to") || (w == "nearer" && next == "to")) {
      const std::string t = target_after(i + 1);
      if (t.empty()) continue;
      DirHit d;
      d.at = i;
      if (t == "me") d.direction = "backward";
      else if (t[0] == '=') d.direction = t.substr(1);
      else d.toward = t;
      out.push_back(d);
      continue;
    }
    if ((w == "away" && next == "from") || (w == "further" && next == "from")) {
      const std::string t = target_after(i + 2);
      if (t.empty()) continue;
      DirHit d;
      d.at = i;
      if (t == "me") d.direction = "forward";
      else if (t[0] == '=') d.direction = opposite(t.substr(1));
      else d.away_from = t;
      out.push_back(d);
      continue;
    }
    if (w == "closer" && next != "to") {
      out.push_back({"", "robot", "", i});
      continue;
    }
    if ((w == "away" || w == "further") && next != "from" && !is_direction(next)) {
      // "further away", "push it away"
      if (w == "further" && (next == "away" || is_direction(next))) continue;
      out.push_back({"forward", "", "", i});
      continue;
    }
    if (w == "back" || w == "front") {
      // "to the back", "toward the back" -> forward; "to the front" -> backward.
      if (next == "edge" || next == "side" || next == "corner" || next == "of" || next == "half" ||
          a.raw(i + 1) == "left" || a.raw(i + 1) == "right")
        continue;
      if (prev == "go" || prev == "undo" || prev == "scratch") continue;
      if (w == "front") {
        if (prev == "the" || prev == "to" || prev == "frontward") out.push_back({"backward", "", "", i});
        continue;
      }
      out.push_back({(prev == "the") ? "forward" : "backward", "", "", i});
      continue;
    }
    if (is_direction(w)) {
      // a side of an anchor phrase ("left edge") is not a direction
      if (next == "edge" || next == "corner" || next == "side" || a.raw(i + 1) == "half") continue;
      if (w == "right" && next == "angle") continue;
      if (w == "up") {
        bool phrasal = false;
        for (std::size_t k = i; k > 0 && k + 5 > i; --k) {
          const std::string& v = a.at(k - 1);
          phrasal = phrasal || v == "line" || a.raw(k - 1) == "lined" || v == "pick" || a.raw(k - 1) == "set" ||
                    v == "stack" || a.raw(k - 1) == "start" || a.raw(k - 1) == "line";
        }
        // "put up a wall", "throw up a tower": building, not a move upward
        const std::string& after = a.at(i + 1) == "a" || a.at(i + 1) == "the" ? a.at(i + 2) : a.at(i + 1);
        phrasal = phrasal || ((prev == "put" || a.raw(i - 1) == "throw" || a.raw(i - 1) == "run") &&
                              (after == "wall" || after == "stack" || a.raw(i + 2) == "tower" || a.raw(i + 1) == "tower"));
        if (phrasal) continue;
      }
      if (w == "down" && (prev == "put" || prev == "set" || prev == "lay")) continue;
      out.push_back({w, "", "", i});
      continue;
    }
    if (w == "raise") out.push_back({"up", "", "", i});
    if (w == "lower") out.push_back({"down", "", "", i});
    if (a.raw(i) == "frontward" || a.raw(i) == "frontwards") out.push_back({"backward", "", "", i});
  }
  // "the robot's left" keeps its direction; drop duplicates of the same word next to each other
  std::vector<DirHit> uniq;
  for (const auto& d : out) {
    if (!uniq.empty() && uniq.back().direction == d.direction && uniq.back().toward == d.toward &&
        uniq.back().away_from == d.away_from && d.at <= uniq.back().at + 2)
      continue;
    // "lift the wall up", "lower it down": one direction
    if (!uniq.empty() && uniq.back().direction == d.direction && (d.direction == "up" || d.direction == "down") &&
        (a.at(uniq.back().at) == "raise" || a.at(uniq.back().at) == "lower"))
      continue;
    uniq.push_back(d);
  }
  return uniq;
}

// The table meant by "the table" in a frame phrase: the support of the selection.
std::string resolve_table(const Analysis& a, const json& selection) {
  const std::string s = default_support(*a.ctx, selection);
  if (!s.empty()) return s;
  // the only support that is not a source of anything
  std::vector<std::string> cands;
  for (const auto& n : a.index->supports()) {
    bool is_source = false;
    for (const auto& t : a.index->movable_types()) {
      const auto srcs = a.index->sources_of(t);
      if (std::find(srcs.begin(), srcs.end(), n) != srcs.end()) is_source = true;
    }
    if (!is_source) cands.push_back(n);
  }
  return cands.size() == 1 ? cands[0] : "";
}

std::vector<Length> free_lengths(const Analysis& a) {
  std::vector<Length> out;
  for (const auto& l : find_lengths(a.w())) {
    bool inside = false;
    for (std::size_t k = l.begin; k < l.end; ++k) inside = inside || a.in_mention[k];
    if (!inside) out.push_back(l);
  }
  if (out.empty()) out = object_lengths(a);
  return out;
}

// Numbers that are neither part of a length, an object's name, an angle nor a count.
std::optional<std::size_t> bare_number(const Analysis& a, const std::vector<Length>& lengths) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a.w()[i].is_num || a.in_mention[i]) continue;
    bool in_len = false;
    for (const auto& l : lengths) in_len = in_len || (i >= l.begin && i < l.end);
    if (in_len) continue;
    const std::string& next = a.at(i + 1);
    if (next == "deg" || next == "rad" || next == "step" || next == "change" || next == "time") continue;
    return i;
  }
  return std::nullopt;
}

const json* last_op(const Context& ctx, std::initializer_list<std::string_view> ops);

namespace {

// "give it a quarter turn", "turn the row": the arrangement the last turn laid (a row, a course,
// a grid) named as one thing, so it turns rigidly about its centre.
bool turns_arrangement(const Analysis& a) {
  if (!a.ctx) return false;
  const PastTurn* t = last_program_turn(*a.ctx);
  if (!t || t->primitives.empty() || !t->primitives.back().is_object()) return false;
  const json& last = t->primitives.back();
  const std::string op = last.value("op", "");
  const bool laid = op == "LINEAR" || op == "GRID" || (op == "WALL" && last.value("layers", 1) == 1);
  if (!laid) return false;
  return a.has_raw("it") || a.has_raw("row") || a.has_raw("line") || a.has_raw("grid") || a.has_raw("course") ||
         a.has_raw("pattern") || a.has_raw("layout");
}

}  // namespace

const json* last_op(const Context& ctx, std::initializer_list<std::string_view> ops) {
  const PastTurn* t = last_program_turn(ctx);
  if (!t) return nullptr;
  for (auto it = t->primitives.rbegin(); it != t->primitives.rend(); ++it) {
    if (!it->is_object() || !it->contains("op")) continue;
    const std::string op = (*it)["op"].get<std::string>();
    for (auto o : ops) {
      if (op == o) return &*it;
    }
  }
  return nullptr;
}

// The most recent MOVE anywhere in the conversation (for "a bit more", "again").
const json* any_last_move(const Context& ctx) {
  for (auto t = ctx.history.rbegin(); t != ctx.history.rend(); ++t) {
    if (t->status != "ok" || !t->primitives.is_array()) continue;
    for (auto it = t->primitives.rbegin(); it != t->primitives.rend(); ++it) {
      if (it->is_object() && (it->value("op", "") == "MOVE" || it->value("op", "") == "OFFSET")) return &*it;
    }
  }
  return nullptr;
}

// Fills the frame of a MOVE from the words; "" result means default frame.
std::optional<std::string> frame_from_words(const Analysis& a, const json& selection, bool& found) {
  found = false;
  for (const auto& f : find_frames(a)) {
    if (f.negated) continue;
    found = true;
    if (f.frame == "table") {
      const std::string t = resolve_table(a, selection);
      return t;
    }
    return f.frame;
  }
  return std::string();
}

// A count next to a size word ("2 high", "3 long", "4 courses") says what to build, never how
// far to move; so does a count of objects with no verb of moving and no plan ("two studs at
// the left end of table 2, then two noggins at the right end").
bool counts_a_structure(const Analysis& a, bool move_verb) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (!is_int(a.w()[i]) || (i < a.in_mention.size() && a.in_mention[i])) continue;  // "table 1"
    const std::string& n = a.raw(i + 1);
    if (n == "high" || n == "long" || n == "wide" || n == "tall" || n == "deep" || a.at(i + 1) == "layer" ||
        n == "rows" || n == "by" || n == "x")
      return true;
    const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
    if (n == "more" || pv == "another" || pv == "by") continue;
    const bool plan = a.ctx && !a.ctx->plan_tasks.empty();
    // "…, then two noggins at the right end": a count of a kind the plan has none of is new
    bool planned_kind = false;
    for (const auto& t : plan ? a.ctx->plan_tasks : std::vector<PlannedTask>{}) {
      for (const auto& o : t.objects) planned_kind = planned_kind || a.index->type_of(o) == a.at(i + 1);
    }
    for (const auto& h : plan ? a.ctx->history : std::vector<PastTurn>{}) {
      if (h.status != "ok" || !h.primitives.is_array()) continue;
      for (const auto& p : h.primitives) {  // a task by count names its kind
        planned_kind = planned_kind || (p.is_object() && p.value("object_type", "") == a.at(i + 1));
      }
    }
    if (!move_verb && !planned_kind && a.index->is_movable_type(a.at(i + 1))) return true;
  }
  return false;
}

bool is_creation_hint(const Analysis& a) {
  return a.has("build") || a.has("pick") || a.has("layer") || a.has("row") || a.has("column");
}

}  // namespace

namespace {

// "the top layer", "the bottom course", "the second row" of the planned wall (or stack): the
// objects of that course, from the task's objects in build order (bottom course first).
std::optional<json> layer_selection(const Analysis& a) {
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string& r = a.raw(i);
    const bool layer_word = w == "layer" || r == "course" || r == "courses" || w == "row" || r == "tier" || r == "level";
    if (!layer_word) continue;
    const std::string& q = a.raw(i - 1);
    int index = 0;  // 1-based from the bottom; negative from the top
    if (q == "top" || q == "upper" || q == "uppermost" || q == "topmost" || q == "highest" || q == "last" ||
        q == "final")
      index = -1;
    else if (q == "bottom" || q == "lower" || q == "lowest" || q == "bottommost" || q == "base" || q == "ground")
      index = 1;
    else if (auto ord = ordinal_word(a.at(i - 1)))
      index = *ord;
    if (index == 0) continue;
    // the planned structure: the last wall (rows of a wall are its courses), else a stack
    for (auto t = a.ctx->plan_tasks.rbegin(); t != a.ctx->plan_tasks.rend(); ++t) {
      if (t->op != "WALL" && t->op != "STACK") continue;
      if (w == "row" && t->op != "WALL") return std::nullopt;
      std::size_t per = 1;
      if (t->op == "WALL") {
        per = 0;
        for (auto h = a.ctx->history.rbegin(); h != a.ctx->history.rend() && !per; ++h) {
          if (h->status != "ok" || !h->primitives.is_array()) continue;
          for (const auto& p : h->primitives) {
            if (!p.is_object() || p.value("op", "") != "WALL") continue;
            const int l = p.value("layers", 0), k = p.value("per_layer", 0);
            if (l > 0 && k > 0 && static_cast<std::size_t>(l * k) == t->objects.size()) per = static_cast<std::size_t>(k);
          }
        }
        if (!per) return std::nullopt;
      }
      const std::size_t layers = t->objects.size() / per;
      if (layers == 0) return std::nullopt;
      const std::size_t k = index < 0 ? layers - 1 : static_cast<std::size_t>(index - 1);
      if (k >= layers) return std::nullopt;
      json objs = json::array();
      for (std::size_t j = k * per; j < (k + 1) * per; ++j) objs.push_back(t->objects[j]);
      return json{{"by", "objects"}, {"objects", objs}};
    }
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace

json parse_selection(const Analysis& a) {
  const auto& idx = *a.index;
  if (auto l = layer_selection(a)) return *l;
  if (auto p = part_selection(a)) return *p;
  // Task nouns first: "the wall", "the grid", "the row", "the tower".
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string& r = a.raw(i);
    std::string task;
    // A task noun names the planned task after a determiner ("the wall", "that grid").
    const std::string& det = i > 0 ? a.at(i - 1) : a.at(a.size());
    const bool determined = det == "the" || det == "that" || det == "this" || a.raw(i - 1) == "whole" ||
                            a.raw(i - 1) == "entire" || det == "new" || det == "your" || det == "my" ||
                            det == "our" || (i > 1 && a.raw(i - 1) == "brick" && a.at(i - 2) == "the");
    if (!determined) continue;
    if (const std::string shape = shape_task(a, i); !shape.empty()) return {{"by", "task"}, {"task", shape}};
    if (w == "wall") task = "WALL";
    else if (w == "grid") task = "GRID";
    else if (w == "line" || (w == "row" && r == "row")) task = "LINEAR";
    else if (r == "tower" || r == "pile" || r == "column" || r == "heap") task = "STACK";
    else if (w == "stack") {
      bool named = false;
      for (const auto& m : a.mentions) named = named || (i >= m.begin && i < m.end && m.by_name);
      if (named) continue;
      bool planned = false;
      for (const auto& t : a.ctx->plan_tasks) planned = planned || t.op == "STACK";
      if (planned || !a.in_mention[i]) task = "STACK";
    }
    if (task == "STACK") {
      // a tower built in place is placements one on another, no STACK task: the plan's objects
      bool stack = false, placed = false;
      for (const auto& t : a.ctx->plan_tasks) stack = stack || t.op == "STACK", placed = placed || t.op == "PLACE";
      if (!stack && placed) return {{"by", "all"}};
    }
    if (!task.empty()) return {{"by", "task"}, {"task", task}};
  }
  std::vector<std::string> names;
  std::string type;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    const std::string t = !m.type.empty() ? m.type : idx.type_of(m.names.empty() ? "" : m.names[0]);
    if (!idx.is_movable_type(t)) continue;
    // "toward brick 3" is a direction target, not the selection.
    if (m.begin > 0 && (a.at(m.begin - 1) == "toward" || a.at(m.begin - 1) == "from" ||
                        (a.at(m.begin - 1) == "to" && m.begin > 1 && a.at(m.begin - 2) == "closer")))
      continue;
    if (m.kind == Mention::Kind::kObject && m.by_name) {
      for (const auto& n : m.names) names.push_back(n);
    } else if (m.kind == Mention::Kind::kType) {
      if (type.empty()) type = t;
      // a colour or material that picks some of them: by name
      if (m.names.size() < idx.of_type(t).size() && !m.names.empty() && names.empty()) {
        json objs = m.names;
        return {{"by", "objects"}, {"objects", objs}};
      }
    }
  }
  if (!names.empty()) return {{"by", "objects"}, {"objects", names}};
  if (!type.empty()) return {{"by", "type"}, {"type", type}};
  return {{"by", "all"}};
}

std::optional<Interpretation> parse_undo_reset(const Analysis& a) {
  const double conf = 0.95 - 0.06 * a.s.corrections;
  const bool reset = a.has("reset") || a.has_seq("start over") || a.has_seq("start again") ||
                     a.has_seq("from scratch") || a.has_seq("begin again") || a.has_seq("start afresh") ||
                     a.has_seq("clean slate") || a.has_seq("remove everything") ||
                     a.has_seq("undo everything") || a.has_seq("undo all") ||
                     a.has_seq("scrap everything") || a.has_seq("scrap it all") ||
                     a.has_seq("scrap the plan") || a.has_seq("throw it all away") ||
                     a.has_seq("start fresh") || a.has_seq("over again from") ||
                     a.has_seq("take everything") || a.has_seq("empty the plan");
  if (reset && !a.has("wall") && !a.has("grid")) return program(json::array({{{"op", "RESET"}}}), conf);
  if (reset && (a.has("reset") || a.has_seq("start over"))) return program(json::array({{{"op", "RESET"}}}), conf - 0.1);
  if (a.has_raw("redo") || a.has_seq("undo the undo")) {
    // "redo": the change the last undo took back, again
    const PastTurn* last = last_program_turn(*a.ctx);
    if (last && last->primitives.size() == 1 && last->primitives[0].value("op", "") == "UNDO" &&
        last->primitives[0].value("steps", 1) == 1) {
      for (auto t = a.ctx->history.rbegin(); t != a.ctx->history.rend(); ++t) {
        if (&*t == last || t->status != "ok" || !t->primitives.is_array() || t->primitives.empty()) continue;
        bool plain = true;
        for (const auto& p : t->primitives) plain = plain && p.value("op", "") != "UNDO" && p.value("op", "") != "RESET";
        if (plain) return program(t->primitives, conf - 0.1);
        break;
      }
    }
    return std::optional<Interpretation>(refuse("There is nothing I can redo: say the change again instead."));
  }
  const bool undo = a.has("undo") || a.has_seq("go back") || a.has_seq("scratch that") || a.has_seq("scrap that") ||
                    a.has_seq("scrap the last") || a.has_seq("scratch the last") || a.has_seq("ditch that") ||
                    a.has_seq("never mind") || a.has_raw("nevermind") || a.has_seq("take that back") ||
                    a.has_seq("put it back") || a.has_seq("back to how it was") ||
                    a.has_seq("back to the way it was") || a.has_seq("as it was") ||
                    a.has_seq("forget that") || a.has_seq("forget it") || a.has_seq("step back");
  if (!undo) return std::nullopt;
  // "go back 5 cm" is a move.
  if (!free_lengths(a).empty()) return std::nullopt;
  int steps = 1;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (is_int(a.w()[i]) && a.w()[i].num <= 50) steps = static_cast<int>(a.w()[i].num);
  }
  if (a.has_raw("twice")) steps = 2;
  if (a.has_raw("thrice")) steps = 3;
  json u = {{"op", "UNDO"}};
  if (steps > 1) u["steps"] = steps;
  return program(json::array({u}), conf);
}

std::string detect_refinement(const Analysis& a) {
  const bool rotate_verb = a.has("rotate") || a.has("clockwise") || a.has("counterclockwise") ||
                           a.has_raw("flip");
  if (rotate_verb) {
    // "turn left" of a move? "turn" is always a rotation here.
    return "ROTATE";
  }
  if (a.has("align") || a.has_raw("flush") || a.has_seq("square up")) return "ALIGN";
  // "push them up against the back edge": "up" is part of the edge phrase, no direction
  if ((a.has_seq("up against") || a.has_seq("right up to") || a.has_seq("hard against")) && a.has_raw("edge") &&
      !is_creation_hint(a))
    return "ALIGN";
  // "centre the wall", "center it on the table"
  for (std::size_t i = 0; i < a.size(); ++i) {
    // "middle of the table", "centre of the bench": a place, no verb
    if (a.at(i) != "center" || a.raw(i) == "middle" || a.raw(i + 1) == "of") continue;
    const bool verb = i == 0 || a.at(i - 1) == "please" || a.at(i - 1) == "and" || a.at(i - 1) == "," ||
                      a.at(i - 1) == "you" || a.at(i - 1) == "now" || a.at(i - 1) == "then";
    if (verb) return "ALIGN";
  }
  const bool move_verb = a.has("move") || a.has("raise") || a.has("lower") ||
                         a.has_raw("go") || a.has_raw("bring") || a.has_raw("put") ||
                         a.has_raw("take") || a.has_raw("get") || a.has_raw("pull") ||
                         a.has_raw("carry") || a.has_raw("set") || a.has_raw("place") ||
                         a.has_raw("position") || a.has_raw("adjust") || a.has_raw("transfer");
  if (counts_a_structure(a, move_verb || a.has("move"))) return "";  // "a 2 high 3 long wall", "two studs at the left end"
  const bool direction = !find_directions(a).empty();
  const bool amount = find_amount(a).has_value() || !free_lengths(a).empty();
  const bool bare = bare_number(a, free_lengths(a)).has_value();
  if ((move_verb || direction) && (direction || amount || (bare && move_verb && !is_creation_hint(a)))) {
    // "move it to the back edge" / "move it to the middle of the table": alignment
    const auto an = find_anchor(a);
    if (an && an->anchor.find("corner") == std::string::npos && !amount && !direction) return "ALIGN";
    return "MOVE";
  }
  if (move_verb) {
    const auto an = find_anchor(a);
    if (an && (an->anchor == "center" || an->anchor.find("_edge") != std::string::npos)) return "ALIGN";
  }
  if (repeats_last_change(a)) {
    // "again", "another 45", "twice as far": the kind of the last change, a turn or a shift
    if (const PastTurn* t = last_program_turn(*a.ctx);
        t && t->primitives.back().is_object() && t->primitives.back().value("op", "") == "ROTATE")
      return "ROTATE";
    if (any_last_move(*a.ctx)) return "MOVE";
  }
  return "";
}

namespace {

// ROTATE: the angle (a number, "a quarter turn", "to the left": 90), its sense, the pivot.
Interpretation parse_rotate(const Analysis& a, double conf, json sel) {
  const auto& ans = a.answer;
  // Angle from words outside object names.
  std::vector<Word> masked = a.w();
  for (std::size_t i = 0; i < masked.size(); ++i) {
    if (a.in_mention[i]) masked[i].is_num = false, masked[i].w = "#";
  }
  auto ang = find_angle(masked);
  double deg = 0;
  if (ang) {
    deg = ang->deg;
    if (!ang->explicit_unit) conf -= 0.08;
  } else if (a.has("perpendicular") || a.has_raw("sideways") || a.has_raw("crosswise")) {
    deg = 90;
  } else if (a.has_raw("flip") || a.has_raw("around") || a.has_raw("round")) {
    deg = 180;
  } else if (a.has_seq("front to back") || a.has_seq("left to right") || a.has_seq("back to front") ||
             a.has_seq("right to left") || a.has_raw("lengthwise") || a.has_raw("crossways")) {
    deg = 90;  // "turn them so they run front to back": the other way round
    conf -= 0.05;
  } else if (a.has("left") || a.has("right")) {
    deg = 90;  // "turn it to the left": a quarter turn, as people mean it
    conf -= 0.05;
  } else if (ans.count) {
    deg = ans.count;
  } else if (const json* rt = last_op(*a.ctx, {"ROTATE"});
             rt && (a.has("more") || a.has("again") || a.has_raw("another") || a.has_raw("same"))) {
    deg = std::fabs(rt->value("angle_deg", 90.0));  // "again", "once more": the same turn
  } else if (auto am = find_amount(a)) {
    // "turn it slightly", "rotate it a bit": small turns, like the vague distances
    const std::string& v = am->amount;
    deg = v == "tiny" ? 2 : v == "slightly" ? 5 : v == "a_bit" ? 10 : v == "somewhat" ? 15 : 45;
    conf -= 0.1;
  } else {
    return clarify("How far should I turn them: 90 degrees, 180 degrees or 45 degrees?",
                   {"90 degrees", "180 degrees", "45 degrees"}, 0.4);
  }
  const bool cw = a.has("clockwise") || (a.has("right") && !a.has("counterclockwise"));
  const bool ccw = a.has("counterclockwise") || a.has("left");
  if (cw && !ccw && deg > 0) deg = -deg;
  const bool repeat = a.has("more") || a.has("again") || a.has_raw("another");
  if (const json* rt = last_op(*a.ctx, {"ROTATE"}); rt && repeat && !cw && !ccw) {
    // "another 45": the same way round and the same objects as the last turn
    if (rt->value("angle_deg", 0.0) < 0 && deg > 0) deg = -deg;
    if (sel == json({{"by", "all"}}) && rt->contains("selection")) sel = (*rt)["selection"];
    if (rt->contains("pivot")) {
      json r0 = {{"op", "ROTATE"}, {"selection", sel}, {"angle_deg", deg}, {"pivot", (*rt)["pivot"]}};
      if (std::fabs(deg) > 360 || deg == 0) return refuse("I can turn things by at most 360 degrees either way.");
      return program(json::array({r0}), conf);
    }
  }
  if (std::fabs(deg) > 360 || deg == 0) return refuse("I can turn things by at most 360 degrees either way.");
  json r = {{"op", "ROTATE"}, {"selection", sel}, {"angle_deg", deg}};
  // "turn the row so it runs front to back": the row as a whole, about its centre
  const bool runs = (a.has_raw("runs") || a.has_raw("run") || a.has_raw("running")) &&
                    (a.has_seq("front to back") || a.has_seq("left to right") || a.has_seq("back to front") ||
                     a.has_seq("right to left"));
  const bool row_named = sel.value("by", "") == "task" && sel.value("task", "") != "";
  if (runs && row_named && (a.has_raw("it") || a.has_raw("row") || a.has_raw("line") || a.has_raw("wall")))
    r["pivot"] = "group";
  else if (a.has_raw("together") || a.has_seq("as a group") || a.has_seq("as a whole") ||
      a.has_seq("as one") || a.has_seq("as a unit") || a.has_seq("the whole"))
    r["pivot"] = "group";
  else if (a.has_seq("own center") || a.has_seq("own axis") || a.has_seq("their center"))
    r["pivot"] = "each";
  else if (a.has_seq("its center") || a.has_seq("its middle") || a.has_seq("about the center") ||
           a.has_seq("around the center") || a.has_seq("about the middle") || a.has_seq("around the middle"))
    r["pivot"] = "group";
  else if (a.has_raw("individually") || a.has_raw("separately") || a.has_seq("in place") ||
           a.has_seq("each one") || a.has_seq("on the spot") || a.has_seq("one by one") ||
           a.has_seq("its own"))
    r["pivot"] = "each";
  else if (a.has_seq("the course") || a.has_seq("that course") || a.has_seq("this course"))
    r["pivot"] = "group";  // "swing the course round": a course of a wall turns as one
  else if (turns_arrangement(a))
    r["pivot"] = "group";  // "give it a quarter turn" after a row: the row turns, not each brick
  return program(json::array({r}), conf);
}

// ALIGN: which edge or the centre, of which surface.
Interpretation parse_align(const Analysis& a, double conf, json sel) {
  std::string to, to2;
  auto an = find_anchor(a);
  if (an) {
    to = an->anchor;
    if (to.size() > 5 && to.substr(to.size() - 5) == "_side") to = to.substr(0, to.size() - 5) + "_edge";
    if (to.find("corner") != std::string::npos) {
      // a corner is flush with two edges: "back_left_corner" -> back_edge, left_edge
      const std::size_t u = to.find('_');
      const std::size_t v = to.find('_', u + 1);
      to2 = to.substr(u + 1, v - u - 1) + "_edge";
      to = to.substr(0, u) + "_edge";
    }
  }
  if (to.empty()) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string& w = a.at(i);
      if (w == "left" || w == "right") { to = w + "_edge"; break; }
      if (w == "front") { to = "front_edge"; break; }
      if (w == "back" || w == "forward") { to = "back_edge"; break; }
      if (w == "center") { to = "center"; break; }
    }
  }
  if (to.empty()) {
    return clarify("What should I line them up with: the left edge, the right edge, the front edge, the back "
                   "edge or the centre of the table?",
                   {"left edge", "right edge", "front edge", "back edge", "center"});
  }
  if (to == "center" && (a.has_seq("left to right") || a.has_seq("side to side") || a.has_seq("right to left")))
    to = "center_x";  // "centre it left to right": along x only (CONTRACT §2)
  else if (to == "center" && (a.has_seq("front to back") || a.has_seq("back to front")))
    to = "center_y";
  json al = {{"op", "ALIGN"}, {"selection", sel}, {"to", to}};
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1 &&
        !a.index->is_movable_type(a.index->type_of(m.names[0]))) {
      al["of"] = m.names[0];
      break;
    }
    if (m.kind == Mention::Kind::kMissing) {
      return clarify("There is no " + m.missing + " here. Which one do you mean: " + or_list(a.index->supports()) + "?",
                     a.index->supports());
    }
  }
  json prog = json::array({al});
  if (!to2.empty()) {
    al["to"] = to2;
    prog.push_back(al);
  }
  return program(prog, conf);
}

// MOVE: directions, distances (or a vague amount), the frame.
Interpretation parse_move(const Analysis& a, double conf, json sel) {
  const auto& ans = a.answer;
  auto dirs = find_directions(a);
  auto lengths = free_lengths(a);
  auto amount = find_amount(a);
  if (const auto m = vague_measure(a); m && find_lengths(a.w()).empty()) {
    return clarify("How far is " + *m + " for you? Say it in cm or mm.", {"5 cm", "10 cm", "20 cm"});
  }
  bool frame_found = false;
  auto frame = frame_from_words(a, sel, frame_found);
  if (frame_found && frame && frame->empty()) {
    return clarify("Which table should the direction be relative to: " + or_list(a.index->supports()) + "?",
                   a.index->supports());
  }
  const json* last = any_last_move(*a.ctx);
  if (dirs.empty() && !ans.direction.empty()) dirs.push_back({ans.direction, "", "", 0});
  const bool repeat_move = last && repeats_last_change(a);
  if (dirs.empty() && repeat_move) {
    // "a bit more", "again": the same way as last time
    DirHit d;
    d.direction = last->value("direction", "");
    d.toward = last->value("toward", "");
    d.away_from = last->value("away_from", "");
    dirs.push_back(d);
    if (sel == json({{"by", "all"}}) && last->contains("selection")) sel = (*last)["selection"];
    if (!frame_found && last->contains("frame")) frame = (*last)["frame"].get<std::string>(), frame_found = true;
    const bool one_more_time = a.has_seq("more time") || a.has_seq("more times");  // "one more time"
    if (lengths.empty() && !amount && last->contains("magnitude_m") && (one_more_time || !bare_number(a, lengths))) {
      lengths.push_back({(*last)["magnitude_m"].get<double>() * repeat_factor(a), 0, 0});
    }
    if (lengths.empty() && !amount && last->contains("amount")) {
      amount = AmountHit{(*last)["amount"].get<std::string>(), 0, 0};
    }
  }
  if (dirs.empty()) {
    if (const std::string where = unknown_destination(a); !where.empty()) {
      const auto places = a.index->supports();
      return clarify("There is no " + where + " here. Where should I put them: " + or_list(places) + "?", places);
    }
    return clarify("Which way should I move them: left, right, forward or backward?",
                   {"left", "right", "forward", "backward"});
  }
  // Magnitude: a length, a bare number (ask for the unit), or a vague amount.
  if (lengths.empty() && !amount) {
    if (auto bn = bare_number(a, lengths)) {
      const double v = a.w()[*bn].num;
      if (!ans.unit.empty()) {
        lengths.push_back({v * unit_metres(ans.unit).value_or(0.01), *bn, *bn + 1});
      } else if (repeat_move && last->contains("magnitude_m") && v > 0) {
        // "another 5" after "10 cm": the unit closest in size to the last shift
        const double lm = (*last)["magnitude_m"].get<double>();
        double best = 0.01, err = 1e18;
        auto whole = [&](double u) { return std::fabs(lm / u - std::round(lm / u)) < 1e-6; };
        const bool imperial = !whole(0.001) && (whole(0.0254) || whole(0.3048));
        for (double u : {0.001, 0.01, 0.0254, 0.3048, 1.0}) {
          if (imperial != (u == 0.0254 || u == 0.3048)) continue;  // the same system of units
          const double e = std::fabs(std::log(v * u / lm));
          if (e < err) err = e, best = u;
        }
        lengths.push_back({v * best, *bn, *bn + 1});
      } else {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return clarify(std::string("Did you mean ") + buf + " cm or " + buf + " mm?",
                       {std::string(buf) + " cm", std::string(buf) + " mm"});
      }
    }
  }
  json prog = json::array();
  for (std::size_t k = 0; k < dirs.size() && k < 8; ++k) {
    const auto& d = dirs[k];
    json mv = {{"op", "MOVE"}, {"selection", sel}};
    if (!d.direction.empty()) {
      mv["direction"] = d.direction;
    } else {
      const std::string t = !d.toward.empty() ? d.toward : d.away_from;
      if (t[0] == '?') {
        return clarify("Which one should I move them toward: " + or_list(a.index->supports()) + "?",
                       a.index->supports());
      }
      mv[!d.toward.empty() ? "toward" : "away_from"] = t;
    }
    // the length nearest to this direction
    if (!lengths.empty()) {
      std::size_t best = 0;
      if (dirs.size() > 1) {
        long best_d = 1 << 30;
        for (std::size_t j = 0; j < lengths.size(); ++j) {
          long dist = static_cast<long>(lengths[j].begin) - static_cast<long>(d.at);
          if (dist < 0) dist = -dist;
          if (dist < best_d) best_d = dist, best = j;
        }
        if (lengths.size() == dirs.size()) best = k;
      }
      const double m = lengths[best].metres;
      if (m <= 0) return reject("A move needs a distance greater than zero.");
      if (m > 10.0) return refuse("That is too far: I can move things at most 10 m in one change.");
      mv["magnitude_m"] = m;
    } else if (amount) {
      mv["amount"] = amount->amount;
    } else {
      mv["amount"] = "a_bit";
      conf -= 0.15;
    }
    if (!d.direction.empty()) {
      if (is_compass(d.direction)) mv["frame"] = "world";
      else if (frame_found && frame && !frame->empty()) mv["frame"] = *frame;
    }
    prog.push_back(mv);
  }
  return program(prog, conf);
}

}  // namespace

Interpretation parse_refinement(const Analysis& a, const std::string& op) {
  double conf = 0.95 - 0.06 * a.s.corrections;
  json sel = parse_selection(a);
  if (op == "ROTATE") return parse_rotate(a, conf, sel);
  if (op == "ALIGN") return parse_align(a, conf, sel);
  return parse_move(a, conf, sel);
}

std::optional<Interpretation> parse_correction(const Analysis& a) {
  const bool marker = a.has_raw("meant") || a.has_raw("mean") || a.has_raw("instead") ||
                      a.has_raw("actually") || a.has_raw("rather") || a.has_raw("wrong") ||
                      a.has_raw("opposite") || a.has_seq("other way") || a.has_raw("not") ||
                      (a.size() > 0 && (a.raw(0) == "no" || a.raw(0) == "nope" || a.raw(0) == "sorry" || a.raw(0) == "oops"));
  if (!marker) return std::nullopt;
  double conf = 0.9 - 0.06 * a.s.corrections;
  const auto frames = find_frames(a);
  const bool flip = a.has_raw("opposite") || a.has_seq("other way") || a.has_seq("wrong way") ||
                    a.has_seq("wrong direction") || a.has_seq("other direction");
  if (const json* mv = last_op(*a.ctx, {"MOVE", "OFFSET"})) {
    json m = *mv;
    m["op"] = "MOVE";
    bool changed = false;
    // frame
    std::string pos, neg;
    for (const auto& f : frames) {
      if (f.negated && neg.empty()) neg = f.frame;
      if (!f.negated && pos.empty()) pos = f.frame;
    }
    const json sel = m.value("selection", json{{"by", "all"}});
    auto resolve = [&](const std::string& f) { return f == "table" ? resolve_table(a, sel) : f; };
    if (!pos.empty()) {
      const std::string f = resolve(pos);
      if (f.empty()) return std::nullopt;
      m["frame"] = f;
      changed = true;
    } else if (!neg.empty()) {
      // "not the robot" means the table; "not the table" means the robot
      const std::string f = neg == "robot" ? resolve_table(a, sel) : "robot";
      if (f.empty()) return std::nullopt;
      m["frame"] = f;
      changed = true;
    }
    // direction / magnitude overrides
    auto dirs = find_directions(a);
    if (!dirs.empty()) {
      const auto& d = dirs[0];
      m.erase("direction");
      m.erase("toward");
      m.erase("away_from");
      if (!d.direction.empty()) m["direction"] = d.direction;
      else if (!d.toward.empty() && d.toward[0] != '?') m["toward"] = d.toward;
      else if (!d.away_from.empty() && d.away_from[0] != '?') m["away_from"] = d.away_from;
      else return std::nullopt;
      changed = true;
    } else if (flip) {
      if (m.contains("direction")) m["direction"] = opposite(m["direction"].get<std::string>());
      else if (m.contains("toward")) m["away_from"] = m["toward"], m.erase("toward");
      else if (m.contains("away_from")) m["toward"] = m["away_from"], m.erase("away_from");
      changed = true;
    }
    const auto lengths = free_lengths(a);
    const auto amount = find_amount(a);
    if (!lengths.empty()) {
      if (lengths[0].metres <= 0 || lengths[0].metres > 10.0) return std::nullopt;
      m.erase("amount");
      m["magnitude_m"] = lengths[0].metres;
      changed = true;
    } else if (amount) {
      m.erase("magnitude_m");
      m["amount"] = amount->amount;
      changed = true;
    }
    if (!changed) return std::nullopt;
    if (m.contains("direction") && is_compass(m["direction"].get<std::string>())) m["frame"] = "world";
    if (!m.contains("direction")) m.erase("frame");
    return program(json::array({{{"op", "UNDO"}}, m}), conf);
  }
  if (const json* rt = last_op(*a.ctx, {"ROTATE"})) {
    json r = *rt;
    bool changed = false;
    std::vector<Word> masked = a.w();
    for (std::size_t i = 0; i < masked.size(); ++i) {
      if (a.in_mention[i]) masked[i].is_num = false, masked[i].w = "#";
    }
    double deg = r["angle_deg"].get<double>();
    if (auto ang = find_angle(masked)) deg = std::copysign(ang->deg, deg), changed = true;
    if (a.has("clockwise") && !a.has("counterclockwise")) deg = -std::fabs(deg), changed = true;
    else if (a.has("counterclockwise")) deg = std::fabs(deg), changed = true;
    else if (flip) deg = -deg, changed = true;
    if (!changed || std::fabs(deg) > 360 || deg == 0) return std::nullopt;
    r["angle_deg"] = deg;
    return program(json::array({{{"op", "UNDO"}}, r}), conf);
  }
  // "no, the yellow one", "sorry, I meant brick 4", "no, Table 3": the same task with other
  // objects or another place
  const PastTurn* t = last_program_turn(*a.ctx);
  if (!t || t->primitives.size() != 1 || !find_directions(a).empty() || !detect_task(a).empty()) return std::nullopt;
  json p = t->primitives.back();
  const std::string op = p.value("op", "");
  if (op != "PLACE" && op != "WALL" && op != "GRID" && op != "LINEAR" && op != "STACK") return std::nullopt;
  const auto& idx = *a.index;
  std::string type = p.value("object_type", "");
  if (type.empty() && p.contains("objects") && !p["objects"].empty()) type = idx.type_of(p["objects"][0].get<std::string>());
  std::vector<std::string> objects, places;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing || m.names.empty()) continue;
    const std::string mt = !m.type.empty() ? m.type : idx.type_of(m.names[0]);
    if (idx.is_movable_type(mt)) {
      if (m.kind == Mention::Kind::kObject) objects.insert(objects.end(), m.names.begin(), m.names.end());
    } else if (m.names.size() == 1) {
      places.push_back(m.names[0]);
    }
  }
  if (objects.empty() && op == "PLACE" && p.contains("objects") && !type.empty()) {
    // "the yellow one": an attribute of the kind just placed
    std::vector<std::string> keep;
    bool any = false;
    for (const auto& n : idx.of_type(type)) {
      const auto* o = idx.scene().find(n);
      for (std::size_t i = 0; i < a.size(); ++i) {
        for (const std::string& v : {o->color, o->material, o->label}) {
          std::string lv;
          for (char c : v) lv.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
          if (!lv.empty() && (a.raw(i) == lv || a.at(i) == lv)) {
            any = true;
            if (std::find(keep.begin(), keep.end(), n) == keep.end()) keep.push_back(n);
          }
        }
      }
    }
    if (any && keep.size() == 1) objects = keep;
    else if (any && !keep.empty()) {
      return clarify("Which " + type + " do you mean: " + or_list(keep) + "?", keep);
    }
  }
  bool changed = false;
  if (!objects.empty() && op == "PLACE" && p.contains("objects")) {
    p["objects"] = objects;
    changed = true;
  }
  if (places.size() == 1 && objects.empty() && p.contains("target") && places[0] != p.value("target", "") &&
      places[0] != p.value("source", "")) {
    p["target"] = places[0];
    changed = true;
  }
  if (!changed) return std::nullopt;
  return program(json::array({{{"op", "UNDO"}}, p}), conf - 0.05);
}

}  // namespace mortar::interpret::internal
