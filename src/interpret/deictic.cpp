#include "deictic.hpp"

namespace mortar::interpret::internal {

namespace {

// "there"/"here" as the place something goes ("put it there", "over here"), not "is there".
bool points_at_a_place(const Analysis& a, std::size_t i) {
  const std::string& r = a.raw(i);
  if (r != "there" && r != "here") return false;
  const std::string& pv = i > 0 ? a.raw(i - 1) : a.raw(a.size());
  const std::string& nx = a.raw(i + 1);
  if (nx == "is" || nx == "are" || nx == "was" || nx == "were" || nx == "s" || pv == "is" || pv == "are") return false;
  if (pv == "hi" || pv == "hello" || pv == "hey" || pv == "thanks" || pv == "from" || pv == "on") return false;
  return true;
}

bool names_a_place(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || m.names.empty()) continue;
    if (!a.index->is_movable_type(a.index->type_of(m.names[0]))) return true;  // a surface
  }
  return find_anchor(a).has_value();
}

bool anything_to_refer_to(const Analysis& a) {
  if (!a.ctx->plan_tasks.empty()) return true;
  for (const auto& t : a.ctx->history) {
    if (t.status == "ok") return true;
  }
  return false;
}

}  // namespace

std::optional<Interpretation> unresolved_pointing(const Analysis& a) {
  if (!a.ctx) return std::nullopt;
  const bool verb = a.has("put") || a.has("move") || a.has("pick");
  if (!verb) return std::nullopt;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!points_at_a_place(a, i) || names_a_place(a)) continue;
    std::vector<std::string> places = a.index->supports();
    if (places.size() > 4) places.resize(4);
    return clarify("Where is \"" + a.raw(i) + "\"? I cannot see where you point: say the surface or the spot, for "
                   "example " + (places.empty() ? std::string("\"on the table\"") : "\"on " + places[0] + "\"") + ".",
                   places);
  }
  // "move it", "put that one on the bench" with nothing planned or said before
  // (a pronoun after any other noun phrase may point back at it: "take the top layer off the
  // pallet and stack it")
  bool object_named = false, pronoun = false, said_before = false;
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) {
      pronoun = pronoun || !said_before;
      continue;
    }
    said_before = true;
    if (!m.names.empty() && a.index->is_movable_type(a.index->type_of(m.names[0]))) object_named = true;
  }
  for (std::size_t i = 0; i < a.size() && pronoun; ++i) {
    const std::string& r = a.raw(i);
    if (r == "it" || r == "them" || r == "that" || r == "they") break;  // nothing before it to point back at
    const std::string& w = a.at(i);
    if (w == "layer" || w == "wall" || w == "row" || w == "grid" || w == "stack" || r == "tower") pronoun = false;
  }
  if (pronoun && !object_named && !anything_to_refer_to(a))
    return clarify("Which object do you mean? Nothing is planned yet, so \"it\" points at nothing.",
                   a.index->movable_types());
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
