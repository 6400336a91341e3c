// Verifies the interpreter's tokenizer, edit distance, number words and unit parsing against
// hand-computed values (English number words, SI and imperial unit definitions).
#include <gtest/gtest.h>

#include "lexicon.hpp"
#include "numbers.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {
namespace {

scene::Scene empty_scene() { return scene::Scene("empty", scene::RobotSetup{}, {}); }

double first_length(const std::string& text) {
  const auto s = analyse(text, empty_scene());
  const auto l = find_lengths(s.words);
  return l.empty() ? -1.0 : l[0].metres;
}

TEST(InterpretText, SplitsNumbersUnitsAndNames) {
  EXPECT_EQ(split_tokens("Move 10cm left!"), (std::vector<std::string>{"move", "10", "cm", "left", "!"}));
  EXPECT_EQ(split_tokens("a 3x3 grid"), (std::vector<std::string>{"a", "3", "x", "3", "grid"}));
  EXPECT_EQ(split_tokens("put brick_3 on Table_2."), (std::vector<std::string>{"put", "brick_3", "on", "table_2", "."}));
  EXPECT_EQ(split_tokens("the robot's left"), (std::vector<std::string>{"the", "robot", "'s", "left"}));
  EXPECT_EQ(split_tokens("6\" and 2'"), (std::vector<std::string>{"6", "inch", "and", "2", "foot"}));
  EXPECT_EQ(split_tokens("1.5 m"), (std::vector<std::string>{"1.5", "m"}));
  EXPECT_EQ(split_tokens("45\xC2\xB0"), (std::vector<std::string>{"45", "deg"}));
}

TEST(InterpretText, EditDistanceCountsASwapOnce) {
  EXPECT_EQ(edit_distance("bircks", "bricks"), 1);
  EXPECT_EQ(edit_distance("tabel", "table"), 1);
  EXPECT_EQ(edit_distance("backwrd", "backward"), 1);
  EXPECT_EQ(edit_distance("wall", "wall"), 0);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3);
}

TEST(InterpretNumbers, NumberWords) {
  auto value = [](const std::string& t) {
    auto s = analyse(t, empty_scene());
    return s.words.empty() || !s.words[0].is_num ? -1.0 : s.words[0].num;
  };
  EXPECT_EQ(value("nine"), 9);
  EXPECT_EQ(value("twenty-five"), 25);
  EXPECT_EQ(value("twenty five"), 25);
  EXPECT_EQ(value("a dozen"), 12);
  EXPECT_EQ(value("half a dozen"), 6);
  EXPECT_EQ(value("a couple of"), 2);
  EXPECT_EQ(value("one hundred"), 100);
  EXPECT_EQ(value("2.5"), 2.5);
  EXPECT_EQ(ordinal_word("second").value_or(0), 2);
  EXPECT_EQ(ordinal_word("3rd").value_or(0), 3);
}

TEST(InterpretNumbers, LengthsInEveryUnit) {
  EXPECT_NEAR(first_length("10 mm"), 0.010, 1e-12);
  EXPECT_NEAR(first_length("10 millimetres"), 0.010, 1e-12);
  EXPECT_NEAR(first_length("10cm"), 0.10, 1e-12);
  EXPECT_NEAR(first_length("5 centimeters"), 0.05, 1e-12);
  EXPECT_NEAR(first_length("2 m"), 2.0, 1e-12);
  EXPECT_NEAR(first_length("1.5 metres"), 1.5, 1e-12);
  EXPECT_NEAR(first_length("1.5 inches"), 0.0381, 1e-12);
  EXPECT_NEAR(first_length("3\""), 0.0762, 1e-12);
  EXPECT_NEAR(first_length("2 ft"), 0.6096, 1e-12);
  EXPECT_NEAR(first_length("1 foot"), 0.3048, 1e-12);
  EXPECT_NEAR(first_length("half a metre"), 0.5, 1e-12);
  EXPECT_NEAR(first_length("a centimetre"), 0.01, 1e-12);
  EXPECT_NEAR(first_length("3 in to the left"), 0.0762, 1e-12);
  EXPECT_NEAR(first_length("five cm"), 0.05, 1e-12);
  EXPECT_LT(first_length("5 in a row"), 0.0);
}

TEST(InterpretNumbers, Angles) {
  auto angle = [](const std::string& t) {
    auto s = analyse(t, empty_scene());
    auto a = find_angle(s.words);
    return a ? a->deg : -1.0;
  };
  EXPECT_EQ(angle("rotate 90 degrees"), 90);
  EXPECT_EQ(angle("a quarter turn"), 90);
  EXPECT_EQ(angle("a half turn"), 180);
  EXPECT_EQ(angle("45\xC2\xB0"), 45);
}

TEST(InterpretLexicon, SynonymsAndTypos) {
  auto words = [](const std::string& t) {
    std::vector<std::string> out;
    for (const auto& w : analyse(t, empty_scene()).words) out.push_back(w.w);
    return out;
  };
  EXPECT_EQ(words("courses tiers"), (std::vector<std::string>{"layer", "layer"}));
  EXPECT_EQ(words("nudge scoot slide"), (std::vector<std::string>{"move", "move", "move"}));
  EXPECT_EQ(words("backwrd"), (std::vector<std::string>{"backward"}));
  EXPECT_EQ(words("anti-clockwise"), (std::vector<std::string>{"counterclockwise"}));
  EXPECT_EQ(words("centre middle"), (std::vector<std::string>{"center", "center"}));
  const auto s = analyse("bircks", empty_scene());
  ASSERT_EQ(s.words.size(), 1u);
  EXPECT_EQ(s.words[0].w, "brick");
  EXPECT_EQ(s.corrections, 1);
}

// A left-out or swapped letter is likelier than a wrong one: "gren" is green, not grey.
TEST(InterpretLexicon, TyposPreferTheLikeliestSlip) {
  auto words = [](const std::string& t) {
    std::vector<std::string> out;
    for (const auto& w : analyse(t, empty_scene()).words) out.push_back(w.w);
    return out;
  };
  EXPECT_EQ(words("gren yelow botom"), (std::vector<std::string>{"green", "yellow", "bottom"}));
  EXPECT_EQ(words("stak frnot rigth thne frist"),
            (std::vector<std::string>{"stack", "front", "right", "then", "first"}));
  EXPECT_EQ(words("wal mor corse singel towr"),
            (std::vector<std::string>{"wall", "more", "layer", "single", "stack"}));
  EXPECT_EQ(words("rest"), (std::vector<std::string>{"rest"}));  // a word, not "reset" misspelt
  EXPECT_EQ(words("10 mil"), (std::vector<std::string>{"10", "mm"}));
  EXPECT_EQ(words("whack bung chuck"), (std::vector<std::string>{"put", "put", "put"}));
  // hyphens and words run together the lexicon does not know are read word by word
  EXPECT_EQ(words("slate-coloured back-row eachother"),
            (std::vector<std::string>{"grey", "coloured", "back", "row", "each", "other"}));
}

// "a wall four high" is a size, not the object wall_4; "wall 4 is red" still names it.
TEST(InterpretNumbers, ACountBeforeADimensionWordIsNoName) {
  auto size_not_name = [](const std::string& t, std::size_t noun) {
    const auto s = analyse(t, empty_scene());
    return count_not_name(s.words, noun, noun + 2);
  };
  EXPECT_TRUE(size_not_name("a wall four high and three long", 1));
  EXPECT_TRUE(size_not_name("an arch 3 courses tall", 1));
  EXPECT_TRUE(size_not_name("a wall 3 by 4", 1));
  EXPECT_TRUE(size_not_name("bricks 5 high", 0));
  EXPECT_FALSE(size_not_name("the wall 4 is red", 1));
  EXPECT_FALSE(size_not_name("move wall 4 left", 1));
}

}  // namespace
}  // namespace mortar::interpret::internal
