#include "mortar/core/words.hpp"

#include <algorithm>
#include <cctype>

namespace mortar {

std::string and_list(const std::vector<std::string>& items, std::size_t max_shown) {
  const std::size_t shown = std::min(items.size(), std::max<std::size_t>(max_shown, 1));
  const std::size_t hidden = items.size() - shown;
  // The last shown item is joined by "and" only when nothing follows it.
  std::string out;
  for (std::size_t i = 0; i < shown; ++i) {
    if (i) out += (i + 1 == shown && hidden == 0) ? " and " : ", ";
    out += items[i];
  }
  if (hidden) out += " and " + std::to_string(hidden) + " more";
  return out;
}

std::string lower_case(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace mortar
