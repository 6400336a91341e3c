#include "patterns.hpp"

#include <map>
#include <set>

namespace mortar::interpret::internal {

namespace {

// The colours the words name that several movable objects share ("red and grey" bricks; a
// colour only one cube has names that cube, as in a tower "black, orange, red").
std::set<std::string> colours_said(const Analysis& a) {
  std::map<std::string, int> per_colour;
  std::set<std::string> scene_colours, out;
  for (const auto& o : a.index->scene().objects()) {
    if (!o.color.empty() && a.index->is_movable_type(o.type) && ++per_colour[o.color] == 2) scene_colours.insert(o.color);
  }
  for (const auto& w : a.w()) {
    if (scene_colours.count(w.w)) out.insert(w.w);
  }
  return out;
}

bool pattern_word(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r.starts_with("alternat") || r.starts_with("checker") || r.starts_with("chess") || r == "chequerboard" ||
        r == "chequered" || r == "checked" || r == "interleaved" || r == "interleave")
      return true;
  }
  // "in turn", "turn about", "one of each"; "first course red, second course grey"
  if (a.has_seq("in turn") || a.has_seq("turn about") || a.has_seq("turn and turn about"))
    return true;
  int ordinals = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if ((r == "first" || r == "second" || r == "bottom" || r == "top" || r == "next") && a.at(i + 1) == "layer") ++ordinals;
  }
  return ordinals >= 2;
}

// "red grey red grey", "red/grey": colours named one after the other more than once.
bool colour_sequence(const Analysis& a, const std::set<std::string>& colours) {
  int run = 0, best = 0;
  bool slash = false;  // "red/grey"
  const auto& w = a.w();
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (colours.count(w[i].w)) best = std::max(best, ++run);
    else if (w[i].w != "-" && w[i].w != ",") run = 0;
    if (w[i].w == "/" && i > 0 && i + 1 < w.size() && colours.count(w[i - 1].w) && colours.count(w[i + 1].w))
      slash = true;
  }
  return best >= 3 || slash;
}

}  // namespace

std::optional<Interpretation> two_colour_pattern(const Analysis& a) {
  const auto colours = colours_said(a);
  if (colours.size() < 2 || !(pattern_word(a) || colour_sequence(a, colours))) return std::nullopt;
  return refuse("I cannot lay two colours in a pattern yet: I can choose objects by one colour, not which colour "
                "goes in which place of a row, grid or course. Ask for each colour on its own (for example a row "
                "of red ones and then a row of grey ones next to it), or leave the colours to me.");
}

std::optional<Interpretation> swap_places(const Analysis& a) {
  const bool swap = a.has_raw("swap") || a.has_raw("swop") || a.has_raw("exchange") || a.has_raw("interchange") ||
                    a.has_seq("switch places") || a.has_seq("switch the places") || a.has_seq("trade places") ||
                    a.has_seq("change places") || a.has_seq("change them over") || a.has_seq("swap places") ||
                    a.has_seq("switch them") || a.has_seq("switch round") || a.has_seq("switch around") ||
                    (a.has_raw("switch") && a.has_raw("places")) || (a.has_raw("place") && a.has_raw("of") &&
                                                                      a.has_seq("go to"));
  if (!swap) return std::nullopt;
  return refuse("I cannot swap two objects' places yet: each would need the other's spot while it is still taken. "
                "Move one of them aside first, then put each one where you want it.");
}

}  // namespace mortar::interpret::internal
