#include "article_a.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <string_view>

namespace mortar::interpret::internal {

namespace {

// Words that may follow a block called A: what is done with it, where it goes, the next name.
bool follows_a_name(std::string_view r) {
  static const char* const kAfterName[] = {
      "and", "or", "on", "onto", "to", "in", "into", "at", "next", "beside", "behind", "over", "under",
      "then", "from", "is", "with", "up", "off", "back", "left", "right", "forward", "forwards", "backward",
      "backwards", "down", "first", "last", "instead", "should", "goes", "go", "stays", "stay", "where",
      "please", "so", "near", "by", "between", "beneath", "atop", "upon", "above", "below", "against",
      "toward", "towards", "away", "closer", "nearer", "too", "as", "aside", "out", "around", "round",
      "clockwise", "anticlockwise", "counterclockwise", "only", "alone", "itself", "block", "cube", "'s"};
  return std::any_of(std::begin(kAfterName), std::end(kAfterName), [&](const char* s) { return r == s; });
}

}  // namespace

bool reads_as_article(const std::vector<Word>& w, std::size_t i) {
  if (i >= w.size() || w[i].raw != "a") return false;
  if (i > 0 && (w[i - 1].raw == "the" || w[i - 1].raw == "block" || w[i - 1].raw == "cube" ||
                w[i - 1].raw == "letter" || w[i - 1].raw == "blocks"))
    return false;  // "the A block", "block A"
  if (i + 1 >= w.size()) return false;
  const Word& n = w[i + 1];
  if (n.is_num || n.raw.empty() || !std::isalpha(static_cast<unsigned char>(n.raw[0]))) return false;
  if (n.raw.size() == 1) return false;  // "a b and c": three names
  return !follows_a_name(n.raw) && !follows_a_name(n.w);
}

}  // namespace mortar::interpret::internal
