#include "numbers.hpp"

#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>

namespace mortar::interpret::internal {

namespace {

constexpr std::array<std::pair<std::string_view, int>, 28> kNumberWords = {{
    {"zero", 0},     {"one", 1},        {"two", 2},       {"three", 3},    {"four", 4},
    {"five", 5},     {"six", 6},        {"seven", 7},     {"eight", 8},    {"nine", 9},
    {"ten", 10},     {"eleven", 11},    {"twelve", 12},   {"thirteen", 13}, {"fourteen", 14},
    {"fifteen", 15}, {"sixteen", 16},   {"seventeen", 17}, {"eighteen", 18}, {"nineteen", 19},
    {"twenty", 20},  {"thirty", 30},    {"forty", 40},    {"fifty", 50},   {"sixty", 60},
    {"seventy", 70}, {"eighty", 80},    {"ninety", 90},
}};

constexpr std::array<std::pair<std::string_view, int>, 12> kOrdinals = {{
    {"first", 1}, {"second", 2}, {"third", 3}, {"fourth", 4}, {"fifth", 5}, {"sixth", 6},
    {"seventh", 7}, {"eighth", 8}, {"ninth", 9}, {"tenth", 10}, {"eleventh", 11}, {"twelfth", 12},
}};

bool is_article(const Word& w) { return w.w == "a" || w.w == "an"; }

// Numbers larger than this are not quantities anyone means on a building site (and would not
// fit the planner's integers); they are refused whole, never cut.
constexpr double kMaxNumber = 1e9;

// The value of a decimal token ("10", "1.5"); no exception, whatever its length.
double value_of(const std::string& raw) { return std::strtod(raw.c_str(), nullptr); }

// A number too large to use ("1e309", 400 digits): a word the interpreter does not know, so the
// turn is refused or questioned naming it, and no part of it is read as a number.
bool too_large(const std::string& raw) {
  const bool sci = raw.find('e') != std::string::npos && !raw.empty() && std::isdigit(static_cast<unsigned char>(raw[0]));
  if (!is_decimal(raw) && !sci) return false;
  const double v = value_of(raw);
  return !std::isfinite(v) || std::abs(v) > kMaxNumber;
}

Word unusable_number(const Word& w) {
  Word n = w;
  n.is_num = false;
  n.w = w.raw;
  return n;
}

Word make_num(double v, std::string raw) {
  Word n;
  n.raw = std::move(raw);
  n.is_num = true;
  n.num = v;
  std::string s = std::to_string(v);
  if (v == std::floor(v) && std::abs(v) <= kMaxNumber) s = std::to_string(static_cast<long long>(v));
  n.w = s;
  return n;
}

}  // namespace

std::optional<double> number_word(std::string_view w) {
  for (const auto& [k, v] : kNumberWords) {
    if (w == k) return v;
  }
  return std::nullopt;
}

std::optional<int> ordinal_word(std::string_view w) {
  for (const auto& [k, v] : kOrdinals) {
    if (w == k) return v;
  }
  if (w.size() >= 3) {
    const std::string_view suf = w.substr(w.size() - 2);
    const std::string_view digits = w.substr(0, w.size() - 2);
    if ((suf == "st" || suf == "nd" || suf == "rd" || suf == "th") && is_decimal(digits) &&
        digits.find('.') == std::string_view::npos && digits.size() <= 6) {  // no "99999999999th"
      return static_cast<int>(value_of(std::string(digits)));
    }
  }
  return std::nullopt;
}

std::optional<double> unit_metres(std::string_view w) {
  if (w == "mm") return 0.001;
  if (w == "cm") return 0.01;
  if (w == "m") return 1.0;
  if (w == "inch") return 0.0254;
  if (w == "foot") return 0.3048;
  return std::nullopt;
}

void merge_numbers(std::vector<Word>& words) {
  std::vector<Word> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const Word& w = words[i];
    auto at = [&](std::size_t k) -> const std::string& {
      static const std::string kEmpty;
      return k < words.size() ? words[k].w : kEmpty;
    };
    // half a dozen / half a metre / half an inch
    if (w.w == "half" && (at(i + 1) == "a" || at(i + 1) == "an")) {
      if (at(i + 2) == "dozen") {
        out.push_back(make_num(6, "half a dozen"));
        i += 2;
        continue;
      }
      if (unit_metres(at(i + 2))) {
        out.push_back(make_num(0.5, "half"));
        i += 1;  // keep the unit
        continue;
      }
    }
    if (is_article(w) && at(i + 1) == "dozen") {
      out.push_back(make_num(12, "a dozen"));
      i += 1;
      continue;
    }
    if (is_article(w) && (at(i + 1) == "couple" || at(i + 1) == "pair")) {
      out.push_back(make_num(2, "a couple"));
      i += 1;
      if (at(i + 1) == "of") ++i;
      continue;
    }
    if (w.w == "dozen" && !out.empty() && out.back().is_num && out.back().num >= 1 && out.back().num <= 100 &&
        out.back().num == std::floor(out.back().num)) {
      out.back() = make_num(out.back().num * 12, out.back().raw + " dozen");  // "two dozen": 24
      if (at(i + 1) == "of") ++i;
      continue;
    }
    if (w.w == "dozen") {
      out.push_back(make_num(12, "dozen"));
      continue;
    }
    // "a few", "several", "a handful of": a fair 3, said back in the plan's message; not before a
    // unit ("a few cm" is no amount to guess)
    {
      const bool few = is_article(w) && (at(i + 1) == "few" || at(i + 1) == "handful");
      const bool several = w.w == "several";
      std::size_t next = i + (few ? 2 : 1);
      if (at(next) == "of") ++next;
      if ((few || several) && !unit_metres(at(next)) && at(next) != "deg" && at(next) != "time" && at(next) != "times") {
        out.push_back(make_num(3, few ? "a " + words[i + 1].raw : w.raw));
        i = next - 1;  // past "of" too, when said
        continue;
      }
    }
    if (too_large(w.raw)) {
      out.push_back(unusable_number(w));
      continue;
    }
    if (w.w == "-" && i + 1 < words.size() && is_decimal(words[i + 1].raw) && !too_large(words[i + 1].raw)) {
      out.push_back(make_num(-value_of(words[i + 1].raw), "-" + words[i + 1].raw));
      ++i;
      continue;
    }
    if (is_decimal(w.raw) && !w.corrected) {
      double v = value_of(w.raw);
      // "1/2 inch", "1 1/2 inches", "3/4"
      if (at(i + 1) == "/" && i + 2 < words.size() && is_decimal(words[i + 2].raw) && !too_large(words[i + 2].raw) &&
          value_of(words[i + 2].raw) > 0) {
        v /= value_of(words[i + 2].raw);
        i += 2;
        out.push_back(make_num(v, w.raw));
        continue;
      }
      if (at(i + 2) == "/" && i + 3 < words.size() && is_decimal(at(i + 1)) && is_decimal(words[i + 3].raw) &&
          !too_large(words[i + 3].raw) && value_of(words[i + 3].raw) > 0 &&
          value_of(at(i + 1)) < value_of(words[i + 3].raw)) {
        v += value_of(words[i + 1].raw) / value_of(words[i + 3].raw);
        i += 3;
        out.push_back(make_num(v, w.raw));
        continue;
      }
      // "1 and a half"
      if (at(i + 1) == "and" && is_article(i + 2 < words.size() ? words[i + 2] : w) &&
          at(i + 3) == "half") {
        v += 0.5;
        i += 3;
      }
      out.push_back(make_num(v, w.raw));
      continue;
    }
    // "the orange ones" stand for objects: "ones" (canonically "one") is no number
    if (auto n = w.raw == "ones" ? std::nullopt : number_word(w.w)) {
      double v = *n;
      std::string raw = w.raw;
      std::size_t j = i;
      if (v >= 20 && v < 100 && v == std::floor(v / 10) * 10) {
        if (auto u = number_word(at(j + 1)); u && *u < 10 && *u > 0) {
          v += *u;
          ++j;
        }
      }
      if (at(j + 1) == "hundred") {
        v *= 100;
        ++j;
        if (at(j + 1) == "and") {
          if (auto u = number_word(at(j + 2))) {
            v += *u;
            j += 2;
          }
        }
      }
      if (at(j + 1) == "and" && j + 2 < words.size() && is_article(words[j + 2]) &&
          at(j + 3) == "half") {
        v += 0.5;
        j += 3;
      }
      out.push_back(make_num(v, raw));
      i = j;
      continue;
    }
    out.push_back(w);
  }
  words = std::move(out);
}

std::vector<Length> find_lengths(const std::vector<Word>& words) {
  std::vector<Length> out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    const bool num = words[i].is_num;
    const bool article = words[i].w == "a" || words[i].w == "an" || words[i].w == "one";
    if (!num && !article) continue;
    if (i + 1 >= words.size()) continue;
    std::string unit = words[i + 1].w;
    std::size_t end = i + 2;
    if (unit == "in" && num) {
      // "5 in" is inches only when it ends the phrase ("5 in to the left", "5 in.")
      const std::string next = end < words.size() ? words[end].w : "";
      const bool phrase_end = next.empty() || is_punct(next) || next == "to" || next == "left" ||
                              next == "right" || next == "forward" || next == "backward" ||
                              next == "back" || next == "up" || next == "down" || next == "and" ||
                              next == "toward" || next == "away" || next == "apart" ||
                              next == "north" || next == "south" || next == "east" ||
                              next == "west" || next == "further" || next == "closer" ||
                              next == "gap" || next == "joint";
      if (!phrase_end) continue;
      unit = "inch";
    }
    auto per = unit_metres(unit);
    if (!per) continue;
    // "a m" is no length, "a metre" is
    if (article && unit == "m" && words[i].w != "one" && words[i + 1].raw.size() < 5) continue;
    double v = num ? words[i].num : 1.0;
    // "1 foot 6 inches", "5 feet 2"
    if (unit == "foot" && end + 1 < words.size() && words[end].is_num && words[end + 1].w == "inch") {
      v = v * 0.3048 + words[end].num * 0.0254;
      out.push_back({v, i, end + 2});
      i = end + 1;
      continue;
    }
    out.push_back({v * *per, i, end});
    i = end - 1;
  }
  return out;
}

std::optional<Angle> find_angle(const std::vector<Word>& words) {
  for (std::size_t i = 0; i < words.size(); ++i) {
    const std::string& w = words[i].w;
    const std::string next = i + 1 < words.size() ? words[i + 1].w : "";
    if (words[i].is_num && (next == "deg" || next == "rad")) {
      double d = words[i].num;
      if (next == "rad") d = d * 180.0 / 3.14159265358979323846;
      return Angle{d, i, i + 2, true};
    }
    if (w == "quarter" && (next == "rotate" || next == "way")) {
      return Angle{90.0, i, i + 2, true};
    }
    // "turn the grid a quarter clockwise", "rotate it a half to the left": a part of a turn
    if ((w == "quarter" || w == "half") && i > 0 && (words[i - 1].w == "a" || words[i - 1].raw == "one") &&
        (next.empty() || is_punct(next) || next == "clockwise" || next == "counterclockwise" || next == "to" ||
         next == "left" || next == "right" || next == "please")) {
      return Angle{w == "quarter" ? 90.0 : 180.0, i - 1, i + 1, true};
    }
    if (w == "half" && (next == "rotate" || next == "circle" || next == "way")) {
      return Angle{180.0, i, i + 2, true};
    }
    if ((w == "full" || w == "whole") && (next == "rotate" || next == "circle")) {
      return Angle{360.0, i, i + 2, true};
    }
    if (w == "right" && next == "angle") return Angle{90.0, i, i + 2, true};
    if (w == "around" || w == "round") {
      const bool end = i + 1 >= words.size() || is_punct(next) || next == "please";
      if (end && i > 0 && (words[i - 1].w == "it" || words[i - 1].w == "them" || words[i - 1].w == "rotate"))
        return Angle{180.0, i, i + 1, true};
    }
    // "an eighth of a turn", "two thirds of a rotation", "a quarter of a turn"
    static const std::pair<const char*, double> kParts[] = {{"half", 2},    {"third", 3},  {"quarter", 4},
                                                           {"sixth", 6},   {"eighth", 8}, {"twelfth", 12}};
    for (const auto& [part, d] : kParts) {
      const std::string_view r = words[i].raw;
      if (w != part && r != part && !(r.size() == std::string_view(part).size() + 1 && r.substr(0, r.size() - 1) == part))
        continue;
      std::size_t k = i + 1;
      if (k < words.size() && words[k].w == "of") ++k;
      else continue;
      if (k < words.size() && (words[k].w == "a" || words[k].w == "an" || words[k].raw == "one")) ++k;
      if (k >= words.size() || words[k].w != "rotate") continue;
      const double n = i > 0 && words[i - 1].is_num ? words[i - 1].num : 1.0;
      return Angle{n * 360.0 / d, i > 0 && words[i - 1].is_num ? i - 1 : i, k + 1, true};
    }
    if (words[i].is_num && (next == "quarter" || next == "quarters") && i + 2 < words.size() &&
        words[i + 2].w == "rotate") {
      return Angle{words[i].num * 90.0, i, i + 3, true};
    }
  }
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (words[i].is_num) return Angle{words[i].num, i, i + 1, false};
  }
  return std::nullopt;
}

bool count_not_name(const std::vector<Word>& w, std::size_t noun, std::size_t after) {
  if (after >= w.size() || noun >= w.size() || after == 0 || !w[after - 1].is_num) return false;
  const std::string& d = w[after].w;
  const std::string& r = w[after].raw;
  const bool plural = w[noun].raw.size() > 1 && w[noun].raw.back() == 's';
  if (plural && (d == "high" || d == "tall" || d == "long" || d == "wide" || d == "deep" || d == "per" || d == "each" ||
                 d == "layer" || d == "row" || d == "column" || d == "in"))
    return true;
  // "a wall four high and three long", "a tower 6 tall", "a wall 3 courses high", "a wall 3 by 4"
  const bool indefinite = noun > 0 && (w[noun - 1].raw == "a" || w[noun - 1].raw == "an");
  const bool by_n = (d == "by" || d == "x") && after + 1 < w.size() && w[after + 1].is_num;
  return indefinite && (d == "high" || d == "tall" || d == "long" || d == "wide" || d == "deep" || d == "layer" ||
                        r == "courses" || r == "course" || r == "layers" || r == "rows" || r == "bricks" ||
                        r == "blocks" || by_n);
}

}  // namespace mortar::interpret::internal
