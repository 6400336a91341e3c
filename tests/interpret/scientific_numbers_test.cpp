// Verifies that the tokenizer and number merging read scientific notation whole (issue 10,
// point 3) and never use part of a number: 9e1 = 90, 5e-1 = 0.5, 2e-1 = 0.2, 1e+1 = 10 by the
// definition of the notation; a number too large to use is no number at all, and no exception.
#include <gtest/gtest.h>

#include "numbers.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {
namespace {

// The numbers merge_numbers reads from the tokens of `text`.
std::vector<double> numbers_in(const std::string& text) {
  std::vector<Word> words;
  for (const auto& t : split_tokens(text)) {
    Word w;
    w.raw = t;
    w.w = t;
    words.push_back(w);
  }
  merge_numbers(words);
  std::vector<double> out;
  for (const auto& w : words) {
    if (w.is_num) out.push_back(w.num);
  }
  return out;
}

TEST(ScientificNumbers, AreReadWhole) {
  EXPECT_EQ(numbers_in("rotate the wall 9e1 degrees"), std::vector<double>{90.0});
  EXPECT_EQ(numbers_in("5e-1 cm"), std::vector<double>{0.5});
  EXPECT_EQ(numbers_in("2e-1 m"), std::vector<double>{0.2});
  EXPECT_EQ(numbers_in("1e+1 mm and 4.5E1 deg"), (std::vector<double>{10.0, 45.0}));
  EXPECT_EQ(numbers_in("rotate 1e9 degrees"), std::vector<double>{1e9});
  EXPECT_EQ(split_tokens("move 2e-1m left"), (std::vector<std::string>{"move", "0.2", "m", "left"}));
}

TEST(ScientificNumbers, WordsThatOnlyLookLikeThemStayWords) {
  EXPECT_EQ(split_tokens("brick_3e1 and 3each"), (std::vector<std::string>{"brick_3e1", "and", "3", "each"}));
  EXPECT_EQ(split_tokens("table2e1"), std::vector<std::string>{"table2e1"});
}

TEST(ScientificNumbers, NumbersTooLargeAreNoNumberAtAll) {
  EXPECT_TRUE(numbers_in("rotate 1e309 degrees").empty());
  EXPECT_TRUE(numbers_in("move it " + std::string(400, '9') + " m").empty());
  EXPECT_TRUE(numbers_in("move it 1e10 mm").empty());
  EXPECT_TRUE(numbers_in("the 99999999999th brick").empty());
}

}  // namespace
}  // namespace mortar::interpret::internal
