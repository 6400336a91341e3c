// Verifies the UTF-8 check, repair and cut against the Unicode standard's Table 3-7 (well-formed
// byte sequences) and its U+FFFD "maximal subpart" practice (Unicode 15, §3.9, Table 3-8).
#include "mortar/core/utf8.hpp"

#include <gtest/gtest.h>

namespace mortar {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";

TEST(Utf8, WellFormedTextIsValid) {
  EXPECT_TRUE(is_valid_utf8(""));
  EXPECT_TRUE(is_valid_utf8("brick_1 on Table 2"));
  EXPECT_TRUE(is_valid_utf8("45\xC2\xB0 \xC3\x97 \xE2\x80\x9C\xF0\x9F\xA7\xB1"));  // ° × “ 🧱
  EXPECT_TRUE(is_valid_utf8("\xF4\x8F\xBF\xBF"));                                   // U+10FFFF
}

TEST(Utf8, IllFormedBytesAreFoundWhereTheyAre) {
  EXPECT_EQ(invalid_utf8_at("ab\xFF"), 2u);
  EXPECT_EQ(invalid_utf8_at("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(invalid_utf8_at("x\xED\xA0\x80"), 1u);     // a surrogate
  EXPECT_EQ(invalid_utf8_at("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(invalid_utf8_at("abc\xC3"), 3u);           // cut short
  EXPECT_EQ(invalid_utf8_at("\x80"), 0u);              // a lone continuation byte
}

TEST(Utf8, RepairReplacesEachMaximalSubpart) {
  // Table 3-8's example: 61 F1 80 80 E1 80 C2 62 80 63 80 BF 64 -> a, FFFD, FFFD, FFFD, b, FFFD, c, FFFD x2, d
  EXPECT_EQ(repair_utf8("\x61\xF1\x80\x80\xE1\x80\xC2\x62\x80\x63\x80\xBF\x64"),
            "a" + kFffd + kFffd + kFffd + "b" + kFffd + "c" + kFffd + kFffd + "d");
  EXPECT_EQ(repair_utf8("ok \xC3\xA9"), "ok \xC3\xA9");
  EXPECT_TRUE(is_valid_utf8(repair_utf8("\xFF\xFE\xC0\xAF\xED\xA0\x80")));
}

TEST(Utf8, ACutNeverSplitsACharacter) {
  const std::string s = "ab\xC3\xA9\xE2\x82\xAC";  // a b é €
  EXPECT_EQ(utf8_prefix(s, 3), "ab");
  EXPECT_EQ(utf8_prefix(s, 4), "ab\xC3\xA9");
  EXPECT_EQ(utf8_prefix(s, 6), "ab\xC3\xA9");
  EXPECT_EQ(utf8_prefix(s, 7), s);
  for (std::size_t n = 0; n <= s.size(); ++n) EXPECT_TRUE(is_valid_utf8(utf8_prefix(s, n))) << n;
  EXPECT_EQ(utf8_shorten(std::string(76, 'x') + "\xC3\xA9\xC3\xA9xxxx", 80), std::string(76, 'x') + "...");
  EXPECT_EQ(utf8_shorten("short", 80), "short");
}

}  // namespace
}  // namespace mortar
