#include "refine_units.hpp"

#include <array>

namespace mortar::interpret::internal {

std::optional<std::string> vague_measure(const Analysis& a) {
  static constexpr std::array<std::string_view, 9> kMeasures = {"hand", "hands", "finger", "fingers", "thumb",
                                                                "palm", "arm", "pencil", "fist"};
  static constexpr std::array<std::string_view, 6> kSpans = {"width", "widths", "length", "lengths", "breadth",
                                                             "span"};
  for (std::size_t i = 0; i < a.size(); ++i) {
    bool measure = false;
    for (auto m : kMeasures) measure = measure || a.raw(i) == m;
    if (!measure || a.in_mention[i]) continue;
    std::size_t k = i + 1;
    if (a.raw(k) == "s" || a.w()[i].possessive) k += a.raw(k) == "s" ? 1 : 0;
    bool span = false;
    for (auto s : kSpans) span = span || a.raw(k) == s;
    // "a finger" / "two fingers" alone is a measure too; "a hand's width", "an arm's length"
    const bool counted = i > 0 && (a.raw(i - 1) == "a" || a.raw(i - 1) == "an" || a.w()[i - 1].is_num);
    if (!span && !counted) continue;
    std::string said;
    for (std::size_t j = i > 0 && counted ? i - 1 : i; j <= (span ? k : i); ++j) {
      said += (said.empty() ? "" : " ") + a.raw(j);
      if (j == i && a.w()[i].possessive) said += "'s";
    }
    return said;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
