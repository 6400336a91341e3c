#include "count_of_them.hpp"

namespace mortar::interpret::internal {

int count_of_them(const Analysis& a, std::size_t from) {
  for (std::size_t i = from; i + 2 < a.size(); ++i) {
    const Word& w = a.w()[i];
    if (!w.is_num || w.num < 1 || w.num > 100 || w.num != static_cast<int>(w.num)) continue;
    const std::string& pron = a.raw(i + 2);
    if (a.raw(i + 1) == "of" && (pron == "them" || pron == "those" || pron == "these")) return static_cast<int>(w.num);
  }
  return 0;
}

}  // namespace mortar::interpret::internal
