#include "repeat_beside.hpp"

#include "numbers.hpp"
#include "sizes.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// The side of the earlier structure the new one goes ("behind it", "to its right", "next to it").
std::string side_said(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r == "behind") return "forward";
    if (r == "front" && i > 0 && a.raw(i - 1) == "in") return "backward";
    if (r == "left" || r == "right") return r;
    if (r == "beside" || r == "alongside" || (r == "next" && a.raw(i + 1) == "to")) return "right";
  }
  return "";
}

// Words that ask for one more of the same: "another", "one more", "the same".
bool asks_for_another(const Analysis& a) {
  return a.has_raw("another") || a.has_seq("one more") || a.has_raw("same");
}

// Words that grow or change the structure itself rather than add a second one.
bool changes_the_structure(const Analysis& a) {
  static const char* const kWords[] = {"top",    "course", "courses", "layer", "layers", "level", "higher",
                                       "taller", "longer", "wider",   "tall",  "high",   "rest",  "remaining"};
  for (const char* w : kWords)
    if (a.has_raw(w)) return true;
  return false;
}

// Only filler besides the "another": "and another", "another one please", "one more".
bool nothing_else_said(const Analysis& a) {
  static const char* const kFiller[] = {"and", "another", "one", "more", "now", "please", "pls", "same",
                                        "the", "again",   "do",  "it",   "of",  "that",   "those", "then"};
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool filler = false;
    for (const char* f : kFiller) filler = filler || a.raw(i) == f;
    if (!filler) return false;
  }
  return true;
}

// A surface other than `target` named in the turn.
bool names_other_surface(const Analysis& a, const std::string& target) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.size() != 1) continue;
    if (!a.index->is_movable_type(a.index->type_of(m.names[0])) && m.names[0] != target) return true;
  }
  return false;
}

// The program of the turn that made the last planned task (its primitive with that op).
std::optional<json> last_task_primitive(const Context& ctx, const std::string& op) {
  for (auto h = ctx.history.rbegin(); h != ctx.history.rend(); ++h) {
    if (h->status != "ok" || !h->primitives.is_array()) continue;
    for (auto p = h->primitives.rbegin(); p != h->primitives.rend(); ++p) {
      if (p->is_object() && p->value("op", "") == op) return *p;
    }
    return std::nullopt;  // the latest accepted turn made something else
  }
  return std::nullopt;
}

}  // namespace

std::string colour_said(const Analysis& a) {
  if (!a.ctx || !a.ctx->scene) return "";
  for (const auto& o : a.ctx->scene->objects()) {
    if (o.color.empty()) continue;
    if (a.has_raw(o.color) || a.has_raw(o.color + "s")) return o.color;
  }
  return "";
}

std::optional<Interpretation> repeat_beside_last(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || !asks_for_another(a) || changes_the_structure(a)) return std::nullopt;
  const PlannedTask& last = a.ctx->plan_tasks.back();
  if (last.op != "WALL" && last.op != "GRID" && last.op != "LINEAR" && last.op != "STACK") return std::nullopt;
  if (last.objects.empty() || names_other_surface(a, last.target)) return std::nullopt;
  const std::string side = side_said(a);
  const std::string colour = colour_said(a);
  if (side.empty() && colour.empty() && !nothing_else_said(a)) return std::nullopt;
  auto prim = last_task_primitive(*a.ctx, last.op);
  if (!prim) return std::nullopt;
  json p = *prim;
  for (const char* k : {"objects", "position", "beside", "anchor", "exclude"}) p.erase(k);
  if (!colour.empty()) {
    p["filter"] = {{"colour", colour}};
    if (p.value("source", "") != p.value("target", "")) p.erase("source");  // wherever they lie
  }
  if (!side.empty()) {
    p["beside"] = {{"object", last.objects.front()}, {"side", side}};
    const auto lengths = find_lengths(a.w());
    if (!lengths.empty()) p["beside"]["gap_m"] = lengths.front().metres;
  }
  return program(json::array({p}), 0.8);
}

std::optional<Interpretation> on_top_of_last(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty() || !a.has_seq("on top")) return std::nullopt;
  const PlannedTask& last = a.ctx->plan_tasks.back();
  // a task of this same turn has no objects chosen yet: its table stands for it (plan/continue.cpp)
  const bool this_turn = last.this_turn && last.objects.empty() && !last.target.empty() &&
                         !a.index->is_movable_type(a.index->type_of(last.target));
  if ((last.op != "WALL" && last.op != "STACK") || (last.objects.empty() && !this_turn)) return std::nullopt;
  if (names_other_surface(a, last.target)) return std::nullopt;
  const auto prim = last_task_primitive(*a.ctx, last.op);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Word& w = a.w()[i];
    if (!w.is_num || w.num == 1) continue;
    // "a course of three yellow ones on top of it": the length of the wall's own courses
    const bool course_length = last.op == "WALL" && prim && i >= 2 && a.at(i - 1) == "of" &&
                               is_layer_word(a, i - 2, "WALL") && w.num == prim->value("per_layer", 0);
    if (!course_length) return std::nullopt;  // "two more on top" is read elsewhere
  }
  const bool one_more = a.has_raw("one") || a.has_raw("another") || a.has_raw("course") || a.has_raw("layer");
  if (!one_more) return std::nullopt;
  json p = {{"op", "CONTINUE"}, {"structure", this_turn ? last.target : last.objects.front()}};
  p[last.op == "WALL" ? "add_layers" : "add_count"] = 1;
  if (const std::string c = colour_said(a); !c.empty()) p["filter"] = {{"colour", c}};
  return program(json::array({p}), 0.8);
}

}  // namespace mortar::interpret::internal
