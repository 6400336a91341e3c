#include "mortar/core/utf8.hpp"

#include <cstdio>

namespace mortar {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD

bool in(unsigned char c, unsigned char lo, unsigned char hi) { return c >= lo && c <= hi; }

// Length of the well-formed sequence at `i` (1…4), or 0; `*prefix` is then the length of its
// longest well-formed beginning (at least 1), the part one U+FFFD replaces.
std::size_t sequence_at(std::string_view s, std::size_t i, std::size_t* prefix) noexcept {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char c = b(0);
  *prefix = 1;
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // the range of the second byte (Table 3-7)
  if (in(c, 0xC2, 0xDF)) {
    n = 2;
  } else if (in(c, 0xE0, 0xEF)) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;
    if (c == 0xED) hi = 0x9F;
  } else if (in(c, 0xF0, 0xF4)) {
    n = 4;
    if (c == 0xF0) lo = 0x90;
    if (c == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (i + k >= s.size()) return 0;
    const bool ok = k == 1 ? in(b(k), lo, hi) : in(b(k), 0x80, 0xBF);
    if (!ok) return 0;
    *prefix = k + 1;
  }
  return n;
}

}  // namespace

std::size_t invalid_utf8_at(std::string_view s) noexcept {
  std::size_t i = 0, prefix = 0;
  while (i < s.size()) {
    const std::size_t n = sequence_at(s, i, &prefix);
    if (n == 0) return i;
    i += n;
  }
  return kUtf8Valid;
}

std::string repair_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  std::size_t i = 0, prefix = 0;
  while (i < s.size()) {
    const std::size_t n = sequence_at(s, i, &prefix);
    if (n == 0) {
      out += kReplacement;
      i += prefix;
    } else {
      out.append(s.substr(i, n));
      i += n;
    }
  }
  return out;
}

std::string_view utf8_prefix(std::string_view s, std::size_t max_bytes) noexcept {
  if (s.size() <= max_bytes) return s;
  std::size_t cut = max_bytes;
  // Step back over continuation bytes (10xxxxxx) to the start of the character that was cut.
  while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;
  return s.substr(0, cut);
}

std::string utf8_shorten(std::string_view s, std::size_t max_bytes, std::string_view ellipsis) {
  if (s.size() <= max_bytes) return std::string(s);
  const std::size_t room = max_bytes > ellipsis.size() ? max_bytes - ellipsis.size() : 0;
  return std::string(utf8_prefix(s, room)) + std::string(ellipsis);
}

std::string byte_hex(std::string_view s, std::size_t at) {
  if (at >= s.size()) return "";
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(static_cast<unsigned char>(s[at])));
  return buf;
}

}  // namespace mortar
