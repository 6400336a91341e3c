#include "name_or_word.hpp"

#include <string>

namespace mortar::interpret::internal {

bool one_as_pronoun(const std::vector<Word>& w, std::size_t j) {
  if (j >= w.size() || w[j].raw != "one" || j + 1 >= w.size()) return false;
  const std::string& n = w[j + 1].w;
  return n == "on" || n == "over" || n == "above" || n == "after" || n == "next" || n == "beside" ||
         n == "by" || n == "behind" || n == "at" || n == "in";
}

bool article_not_name(const std::vector<Word>& w, std::size_t i) {
  if (i >= w.size() || w[i].raw != "a" || i + 1 >= w.size()) return false;
  static const char* const kAfterName[] = {"on", "onto", "at", "and", ",", "then", "to", "in", "is", "goes", "go",
                                           "next", "beside", "under", "over", "atop", "above", "below", "first",
                                           "last", "?", ".", "!", ";", ":", "should", "sits", "up", "down", "or",
                                           "-", "from", "with", "into", "by", "near", "behind", "block", "cube",
                                           "(", ")", "too", "as", "off", "out", "where", "stays", "remains", "has",
                                           "left", "right", "alone", "back", "forward", "itself", "only"};
  const std::string& nx = w[i + 1].raw;
  for (const char* s : kAfterName) {
    if (nx == s) return false;
  }
  return true;
}

}  // namespace mortar::interpret::internal
