#include "colour_groups.hpp"

#include <utility>

#include <algorithm>
#include <cctype>

#include "lexicon.hpp"

namespace mortar::interpret::internal {

const std::vector<std::string>& colour_group(std::string_view raw) {
  static const std::vector<std::string> kWarm = {"red", "orange", "yellow", "pink", "brown", "gold", "amber", "magenta"};
  static const std::vector<std::string> kCool = {"blue", "green", "purple", "violet", "cyan", "teal", "turquoise"};
  static const std::vector<std::string> kPrimary = {"red", "blue", "yellow"};
  static const std::vector<std::string> kSecondary = {"orange", "green", "purple", "violet"};
  static const std::vector<std::string> kNone;
  if (raw == "warm" || raw == "warmer" || raw == "hot") return kWarm;
  if (raw == "cool" || raw == "cooler" || raw == "cold") return kCool;
  if (raw == "primary") return kPrimary;
  if (raw == "secondary") return kSecondary;
  return kNone;
}

bool in_colour_group(const std::vector<std::string>& group, std::string_view colour) {
  std::string c;
  for (char ch : colour) c.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(ch))));
  if (c.empty()) return false;
  const std::string basic = canonical(c);
  return std::find(group.begin(), group.end(), c) != group.end() ||
         std::find(group.begin(), group.end(), basic) != group.end();
}

int lightness(std::string_view colour) {
  static const std::pair<const char*, int> kLight[] = {
      {"white", 95}, {"yellow", 85}, {"pink", 75}, {"orange", 65}, {"grey", 55}, {"gray", 55}, {"green", 50},
      {"red", 45},   {"blue", 35},   {"purple", 35}, {"brown", 30}, {"black", 5}};
  for (const auto& [c, l] : kLight) {
    if (colour == c) return l;
  }
  return -1;
}

int shade_word(std::string_view raw) {
  if (raw == "darkest") return 1;
  if (raw == "palest" || raw == "lightest-coloured" || raw == "lightest-colored") return -1;
  return 0;
}

}  // namespace mortar::interpret::internal
