#include "repeat_last.hpp"

#include <algorithm>

#include "continue_end.hpp"
#include "numbers.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// "another", "one more", "a second / third / fourth", "the next one".
bool asks_for_one_more(const Analysis& a) {
  return a.has_raw("another") || a.has_seq("one more") || a.has_seq("a second") || a.has_seq("a third") ||
         a.has_seq("a fourth") || a.has_seq("a fifth") || a.has_seq("next one");
}

bool only_filler_word(const std::string& w) {
  static const char* const kFiller[] = {"and", "another", "one", "more", "now", "please", "pls", "same", "the",
                                        "again", "do", "it", "of", "that", "then", "ok", "okay", "just", "a",
                                        "course", "layer", "row", "time", "once", "add", "lay", "put", "on"};
  bool filler = w == "." || w == "," || w == "!" || w == "?";
  for (const char* f : kFiller) filler = filler || w == f;
  return filler;
}

// Only filler besides the ask: "and another", "another one please", "one more again".
bool only_filler(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!only_filler_word(a.raw(i))) return false;
  }
  return true;
}

// The program of the last accepted turn, when it is a single primitive.
std::optional<json> last_single_primitive(const Context& ctx) {
  for (auto h = ctx.history.rbegin(); h != ctx.history.rend(); ++h) {
    if (h->status != "ok") continue;
    if (!h->primitives.is_array() || h->primitives.size() != 1 || !h->primitives[0].is_object()) return std::nullopt;
    return h->primitives[0];
  }
  return std::nullopt;
}

// The side of the last object the next one goes ("in front of it", "behind it", "to its left").
std::string side_of_it(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r == "behind") return "forward";
    if (r == "front" && i > 0 && a.raw(i - 1) == "in") return "backward";
    if ((r == "left" || r == "right") && i > 0 && (a.raw(i - 1) == "its" || a.raw(i - 1) == "the")) return r;
    if (r == "beside" || r == "alongside" || (r == "next" && a.raw(i + 1) == "to")) return "right";
  }
  return "";
}

// "and one on the right end too", "now two at the other end": after a row or wall grown at one
// end, the same at the end these words name (only filler, a count and the end said).
std::optional<Interpretation> at_another_end(const Analysis& a, const json& last) {
  if (!last.contains("end")) return std::nullopt;
  const std::string end = continue_end_said(a, 0, a.size());
  if (end.empty()) return std::nullopt;
  int count = last.value("add_count", 1);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (a.w()[i].is_num && a.w()[i].num >= 1 && a.w()[i].num <= 50) {
      count = static_cast<int>(a.w()[i].num);
      continue;
    }
    const bool end_word = r == end || r == "end" || r == "ends" || r == "side" || r == "hand" || r == "too" ||
                          r == "also" || r == "at" || r == "to" || r == "each" || r == "both" || r == "either";
    if (end_word || r == "one" || only_filler_word(r)) continue;
    return std::nullopt;
  }
  json p = last;
  p["end"] = end;
  p["add_count"] = count;
  return program(json::array({p}), 0.8);
}

}  // namespace

std::optional<Interpretation> another_continue(const Analysis& a) {
  if (a.ctx && !a.ctx->plan_tasks.empty()) {
    if (const auto last = last_single_primitive(*a.ctx); last && last->value("op", "") == "CONTINUE") {
      if (auto other = at_another_end(a, *last)) return other;
    }
  }
  if (!a.ctx || a.ctx->plan_tasks.empty() || !asks_for_one_more(a) || !only_filler(a)) return std::nullopt;
  const auto last = last_single_primitive(*a.ctx);
  if (!last || last->value("op", "") != "CONTINUE") return std::nullopt;
  return program(json::array({*last}), 0.8);
}

std::optional<Interpretation> another_place(const Analysis& a) {
  if (!a.ctx || a.ctx->plan_tasks.empty()) return std::nullopt;
  const PlannedTask& task = a.ctx->plan_tasks.back();
  if (task.op != "PLACE" || task.objects.empty()) return std::nullopt;
  const bool on_top = a.has_seq("on top");
  if (!asks_for_one_more(a) && !(on_top && a.has_raw("one") && a.has_raw("more"))) return std::nullopt;
  for (const auto& m : a.mentions) {
    // a named one says which (one the last step placed is "it")
    if (m.kind == Mention::Kind::kObject && m.by_name &&
        std::find(task.objects.begin(), task.objects.end(), m.names.empty() ? "" : m.names[0]) == task.objects.end())
      return std::nullopt;
  }
  const auto last = last_single_primitive(*a.ctx);
  if (!last || last->value("op", "") != "PLACE") return std::nullopt;
  const std::string top = task.objects.back();
  json p = {{"op", "PLACE"}, {"count", 1}, {"object_type", a.index->type_of(top)}};
  if (last->contains("source")) p["source"] = (*last)["source"];
  if (on_top) {
    p["on_top_of"] = top;
    return program(json::array({p}), 0.8);
  }
  std::string side = side_of_it(a);
  const auto lengths = find_lengths(a.w());
  std::optional<double> gap;
  if (!lengths.empty()) gap = lengths.front().metres;
  if (side.empty() && last->contains("next_to") && (only_filler(a) || a.has_raw("spacing") || a.has_raw("gap"))) {
    side = last->value("side", "");  // "and a third, same spacing again"
    if (!gap && last->contains("gap_m")) gap = (*last)["gap_m"].get<double>();
  }
  if (side.empty()) return std::nullopt;
  p["next_to"] = top;
  p["side"] = side;
  if (gap) p["gap_m"] = *gap;
  return program(json::array({p}), 0.8);
}

}  // namespace mortar::interpret::internal
