// Verifies the untrusted-JSON reader against RFC 8259 and the refusals beyond it: line and
// column of a syntax error (counted by hand), a number outside a double (IEEE 754 binary64 ends
// near 1.8e308), a byte order mark, a NUL byte, a repeated key with its field, deep nesting.
#include "mortar/core/json_text.hpp"

#include <gtest/gtest.h>

namespace mortar {
namespace {

std::string problems(std::string_view text) {
  Diagnostics d;
  const auto j = parse_json_text(text, d);
  EXPECT_FALSE(j) << text;
  return d.joined();
}

TEST(JsonText, ReadsWhatRfc8259Allows) {
  Diagnostics d;
  const auto j = parse_json_text("{\"a\": [1, 2.5e2, -1E-3, true, null, \"\xC3\xA9\"], \"b\": {\"c\": {}}}", d);
  ASSERT_TRUE(j) << d.joined();
  EXPECT_DOUBLE_EQ((*j)["a"][1].get<double>(), 250.0);
  EXPECT_EQ((*j)["a"][5], "\xC3\xA9");
  EXPECT_TRUE((*j)["b"]["c"].is_object());
  EXPECT_EQ(*parse_json_text("1.7e308", d), 1.7e308);
}

TEST(JsonText, SyntaxErrorsSayLineAndColumn) {
  EXPECT_NE(problems("{\n  \"a\": [1,, 2]\n}").find("line 2, column 11"), std::string::npos) << problems("{\n  \"a\": [1,, 2]\n}");
  EXPECT_NE(problems("{\"a\": 1").find("line 1, column 8"), std::string::npos) << problems("{\"a\": 1");
  EXPECT_NE(problems("").find("empty"), std::string::npos);
  EXPECT_NE(problems("[1] [2]").find("line 1, column 5"), std::string::npos) << problems("[1] [2]");
}

TEST(JsonText, RefusesWhatReadersDisagreeOn) {
  EXPECT_NE(problems("{\"a\": 1e309}").find("too large"), std::string::npos);
  EXPECT_NE(problems("[0, -1e400]").find("line 1, column"), std::string::npos);
  EXPECT_NE(problems("\xEF\xBB\xBF{}").find("byte order mark"), std::string::npos);
  EXPECT_NE(problems(std::string("{}\0{\"x\":1}", 10)).find("NUL byte at line 1, column 3"), std::string::npos);
  const std::string twice = problems("{\"objects\": [{\"name\": \"a\"}, {\"name\": \"b\", \"name\": \"c\"}]}");
  EXPECT_NE(twice.find("objects[1]: gives the key \"name\" twice"), std::string::npos) << twice;
  EXPECT_NE(problems(std::string(200, '[') + std::string(200, ']')).find("nested more than 128"), std::string::npos);
  EXPECT_NE(problems("{\"name\": \"f\xFCr\"}").find("UTF-8"), std::string::npos) << problems("{\"name\": \"f\xFCr\"}");
}

TEST(JsonText, PositionsCountCharactersNotBytes) {
  EXPECT_EQ(text_position("\xC3\xA9\xC3\xA9x", 4), "line 1, column 3");
  EXPECT_EQ(text_position("a\nb", 2), "line 2, column 1");
}

}  // namespace
}  // namespace mortar
