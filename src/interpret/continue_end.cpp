#include "continue_end.hpp"

namespace mortar::interpret::internal {

namespace {

bool side_word(const std::string& w) { return w == "left" || w == "right" || w == "front" || w == "back"; }

bool end_noun(const std::string& w) { return w == "end" || w == "ends" || w == "side" || w == "hand"; }

}  // namespace

std::string continue_end_said(const Analysis& a, std::size_t b, std::size_t e) {
  for (std::size_t i = b; i + 1 < e; ++i) {
    const std::string& w = a.raw(i);
    const std::string& next = a.raw(i + 1);
    // "each end", "both ends", "either end", "at both sides of the row"
    if ((w == "each" || w == "both" || w == "either") && end_noun(next)) return "both";
  }
  // "the left end", "its right-hand end", "the front end of the row": named as an end
  for (std::size_t i = b; i + 1 < e; ++i) {
    if (side_word(a.raw(i)) && end_noun(a.raw(i + 1))) return a.raw(i);
  }
  // "one more on the right", "add one to the left": the sides, said as a place for the new ones
  for (std::size_t i = b + 2; i < e; ++i) {
    const std::string& w = a.raw(i);
    if (w != "left" && w != "right") continue;
    const std::string& prep = a.raw(i - 2);
    if (a.raw(i - 1) == "the" && (prep == "on" || prep == "to" || prep == "at") && a.raw(i + 1) != "of") return w;
  }
  return "";
}

}  // namespace mortar::interpret::internal
