#include "name_or_word.hpp"

#include <string>

namespace mortar::interpret::internal {

bool one_as_pronoun(const std::vector<Word>& w, std::size_t j) {
  if (j >= w.size() || w[j].raw != "one" || j + 1 >= w.size()) return false;
  const std::string& n = w[j + 1].w;
  return n == "on" || n == "over" || n == "above" || n == "after" || n == "next" || n == "beside" ||
         n == "by" || n == "behind" || n == "at" || n == "in";
}

}  // namespace mortar::interpret::internal
