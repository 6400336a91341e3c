// The sentence form of a list, as the messages use it.
#include "mortar/core/words.hpp"

#include <gtest/gtest.h>

namespace mortar {
namespace {

TEST(Words, ListsReadAsASentenceSaysThem) {
  EXPECT_EQ(and_list({}), "");
  EXPECT_EQ(and_list({"brick_1"}), "brick_1");
  EXPECT_EQ(and_list({"brick_1", "brick_2"}), "brick_1 and brick_2");
  EXPECT_EQ(and_list({"a", "b", "c", "d"}), "a, b, c and d");
}

TEST(Words, ALongListNamesTheFirstAndCountsTheRest) {
  EXPECT_EQ(and_list({"a", "b", "c", "d", "e"}, 2), "a, b and 3 more");
  EXPECT_EQ(and_list({"a", "b", "c"}, 3), "a, b and c");
  EXPECT_EQ(and_list({"a", "b"}, 1), "a and 1 more");
  EXPECT_EQ(and_list({"a", "b"}, 0), "a and 1 more");  // at least one is always named
}

}  // namespace
}  // namespace mortar
