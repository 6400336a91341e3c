#include "utterance_check.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "mortar/core/utf8.hpp"

namespace mortar::session::internal {

namespace {

bool digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// The first number written with digits ("12", "1.5", "9e1", "2E-3") whose value is not finite or
// larger than the limit, as typed; "" when there is none. Digits inside names ("brick_12") are
// not numbers.
std::string first_unusable_number(std::string_view t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!digit(t[i]) || (i > 0 && (word_char(t[i - 1]) || t[i - 1] == '.'))) continue;
    std::size_t j = i;
    while (j < t.size() && digit(t[j])) ++j;
    if (j + 1 < t.size() && t[j] == '.' && digit(t[j + 1])) {
      ++j;
      while (j < t.size() && digit(t[j])) ++j;
    }
    if (j < t.size() && (t[j] == 'e' || t[j] == 'E')) {
      std::size_t k = j + 1;
      if (k < t.size() && (t[k] == '+' || t[k] == '-')) ++k;
      if (k < t.size() && digit(t[k])) {
        while (k < t.size() && digit(t[k])) ++k;
        j = k;
      }
    }
    const std::string token(t.substr(i, j - i));
    const double v = std::strtod(token.c_str(), nullptr);
    if (!std::isfinite(v) || v > kMaxUtteranceNumber) return token;
    i = j;
  }
  return "";
}

}  // namespace

std::optional<std::string> utterance_problem(std::string_view text) {
  if (const std::size_t bad = invalid_utf8_at(text); bad != kUtf8Valid) {
    return "The instruction is not plain text: byte " + byte_hex(text, bad) + " at position " +
           std::to_string(bad + 1) + " is not UTF-8, so nothing was changed. Type it again (send text as UTF-8).";
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    return std::string("The instruction is empty: say what to build or change. Nothing was changed.");
  }
  if (const std::string n = first_unusable_number(text); !n.empty()) {
    return "The number '" + utf8_shorten(n, 24) +
           "' is too large to use: mortar reads numbers up to 1000000000. Nothing was changed; say it "
           "again with the size you mean.";
  }
  return std::nullopt;
}

}  // namespace mortar::session::internal
