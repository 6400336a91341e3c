#pragma once
// Text from outside (a command line, standard input, an HTTP path or header) as UTF-8: where it
// enters it is checked once, and either refused with the place of the first bad byte or repaired
// with U+FFFD; a cut of text never splits a character. Well-formed means the Unicode standard's
// Table 3-7 (no overlong forms, no surrogates, nothing above U+10FFFF).
#include <cstddef>
#include <string>
#include <string_view>

namespace mortar {

inline constexpr std::size_t kUtf8Valid = std::string_view::npos;

// Byte offset of the first byte that does not belong to a well-formed sequence, or kUtf8Valid.
std::size_t invalid_utf8_at(std::string_view s) noexcept;
inline bool is_valid_utf8(std::string_view s) noexcept { return invalid_utf8_at(s) == kUtf8Valid; }

// The text with every ill-formed part (each maximal subpart, as Unicode recommends) replaced by
// U+FFFD; well-formed text comes back unchanged.
std::string repair_utf8(std::string_view s);

// The longest prefix of well-formed `s` of at most `max_bytes` that ends on a character boundary.
std::string_view utf8_prefix(std::string_view s, std::size_t max_bytes) noexcept;

// `s` itself when it fits in `max_bytes`, else a prefix cut at a character boundary followed by
// `ellipsis`, the whole at most `max_bytes` long.
std::string utf8_shorten(std::string_view s, std::size_t max_bytes, std::string_view ellipsis = "...");

// "0xFF" for the byte at `at` (for messages that point at a bad byte).
std::string byte_hex(std::string_view s, std::size_t at);

}  // namespace mortar
