#include "fill_beside.hpp"

#include "structures.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// The side word of "behind", "in front of", "beside", "to the left of" … the existing one.
std::string side_of(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r == "behind") return "forward";
    if (r == "front" && i > 0 && a.raw(i - 1) == "in" && a.raw(i + 1) == "of") return "backward";
    if ((r == "left" || r == "right") && a.raw(i + 1) == "of") return r;
    if (r == "beside" || r == "alongside" || (r == "next" && a.raw(i + 1) == "to")) return "forward";
  }
  return "";
}

bool refers_to_standing(const Analysis& a) {
  return a.has_seq("existing one") || a.has_seq("existing wall") || a.has_seq("the first one") ||
         a.has_seq("the old one") || a.has_seq("the other one") || a.has_seq("that one") || a.has_seq("the one there");
}

}  // namespace

std::optional<Interpretation> beside_standing(TaskFrame& f) {
  const Analysis& a = f.a;
  if (f.op != "WALL" || !(a.has("second") || a.has_raw("another") || a.has_raw("new"))) return std::nullopt;
  if (!refers_to_standing(a)) return std::nullopt;
  const std::string side = side_of(a);
  if (side.empty()) return std::nullopt;
  for (const auto& s : standing_structures(*a.index)) {
    if (s.kind != StandingStructure::Kind::kWall && s.kind != StandingStructure::Kind::kRow) continue;
    const Sizes c = read_sizes(a, "WALL", find_lengths(a.w()));
    json p = {{"op", "WALL"}, {"target", s.support}, {"object_type", s.type}};
    const int layers = c.layers ? c.layers : c.high ? c.high : a.has_seq("same height") ? s.layers : 0;
    const int per = c.per_layer ? c.per_layer : (a.has_seq("same length") || a.has_seq("as long")) ? s.per_layer : 0;
    if (!layers || !per)
      return clarify("How many courses, and how many " + plural(s.type) + " to a course, should the new wall have?",
                     {std::to_string(s.layers) + " courses of " + std::to_string(s.per_layer), "1 course of " +
                                                                                       std::to_string(s.per_layer)});
    p["layers"] = layers;
    p["per_layer"] = per;
    p["beside"] = {{"object", s.objects.front()}, {"side", side}};
    return program(json::array({p}), f.conf - 0.05);
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
