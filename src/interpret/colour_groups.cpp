#include "colour_groups.hpp"

#include <algorithm>
#include <cctype>

#include "lexicon.hpp"

namespace mortar::interpret::internal {

const std::vector<std::string>& colour_group(std::string_view raw) {
  static const std::vector<std::string> kWarm = {"red", "orange", "yellow", "pink", "brown", "gold", "amber", "magenta"};
  static const std::vector<std::string> kCool = {"blue", "green", "purple", "violet", "cyan", "teal", "turquoise"};
  static const std::vector<std::string> kNone;
  if (raw == "warm" || raw == "warmer" || raw == "hot") return kWarm;
  if (raw == "cool" || raw == "cooler" || raw == "cold") return kCool;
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

}  // namespace mortar::interpret::internal
