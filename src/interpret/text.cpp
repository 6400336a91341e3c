#include "text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace mortar::interpret::internal {

namespace {

bool is_word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

// Splits a run like "10cm" or "3x3" at digit/letter boundaries; keeps names ("brick_3"),
// ordinals ("2nd") and letter-then-digit tokens ("a1", "table2") whole.
void push_run(std::string run, std::vector<std::string>& out) {
  if (run.empty()) return;
  // "2x4s", "4x4s": dimension lumber by its plural name, one word (a grid is "2x4" without the s)
  {
    std::size_t i = 0;
    while (i < run.size() && std::isdigit(static_cast<unsigned char>(run[i]))) ++i;
    std::size_t j = i + 1;
    while (j < run.size() && std::isdigit(static_cast<unsigned char>(run[j]))) ++j;
    if (i > 0 && i < run.size() && run[i] == 'x' && j > i + 1 && j + 1 == run.size() && run[j] == 's') {
      out.push_back(run);
      return;
    }
  }
  // "pavers x4", "studs x3": a count after a times sign
  if (run.size() > 1 && run[0] == 'x' &&
      std::all_of(run.begin() + 1, run.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
    out.push_back("x");
    out.push_back(run.substr(1));
    return;
  }
  if (run.find('_') != std::string::npos || !std::isdigit(static_cast<unsigned char>(run[0]))) {
    out.push_back(std::move(run));
    return;
  }
  std::size_t i = 0;
  while (i < run.size() && (std::isdigit(static_cast<unsigned char>(run[i])) || run[i] == '.')) ++i;
  std::string digits = run.substr(0, i);
  std::string rest = run.substr(i);
  if (rest == "st" || rest == "nd" || rest == "rd" || rest == "th") {
    out.push_back(run);
    return;
  }
  while (!digits.empty() && digits.back() == '.') digits.pop_back();
  out.push_back(digits);
  if (rest.empty()) return;
  if (rest[0] == 'x' && rest.size() > 1 && std::isdigit(static_cast<unsigned char>(rest[1]))) {
    out.push_back("x");
    push_run(rest.substr(1), out);
    return;
  }
  push_run(rest, out);
}

// The length of a number in scientific notation at `i` ("9e1", "4.5e-2", "1e+3"), or 0.
std::size_t scientific_at(const std::string& t, std::size_t i) {
  std::size_t j = i;
  const auto digits = [&] {
    const std::size_t from = j;
    while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
    return j > from;
  };
  if (!digits()) return 0;
  if (j + 1 < t.size() && t[j] == '.' && std::isdigit(static_cast<unsigned char>(t[j + 1]))) {
    ++j;
    digits();
  }
  if (j >= t.size() || t[j] != 'e') return 0;
  ++j;
  if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
  if (!digits()) return 0;
  if (j < t.size() && (is_word_char(t[j]) || t[j] == '.') && !std::isalpha(static_cast<unsigned char>(t[j]))) return 0;
  return j - i;
}

// "9e1" as the plain decimal "90", so every reader of numbers sees it whole; a value too large
// to hold stays as it was typed ("1e309"), and the number reader refuses it.
std::string scientific_as_decimal(const std::string& text) {
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v)) return text;
  char buf[1200];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed);
  if (r.ec != std::errc()) return text;
  return std::string(buf, r.ptr);
}

}  // namespace

bool is_decimal(std::string_view s) {
  if (s.empty()) return false;
  int dots = 0;
  bool digit = false;
  for (char c : s) {
    if (c == '.') {
      ++dots;
    } else if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else {
      return false;
    }
  }
  return digit && dots <= 1;
}

bool is_punct(std::string_view s) {
  return s == "," || s == "." || s == "?" || s == "!" || s == ";" || s == ":" || s == "(" ||
         s == ")" || s == "[" || s == "]" || s == "=" || s == "#" || s == "/" || s == "+" ||
         s == "&";
}

std::vector<std::string> split_tokens(std::string_view text) {
  // Normalise non-ASCII signs first.
  std::string t;
  t.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      t.push_back(static_cast<char>(std::tolower(c)));
      continue;
    }
    const std::string_view rest = text.substr(i);
    auto starts = [&](std::string_view p) { return rest.substr(0, p.size()) == p; };
    if (starts("\xC2\xB0")) { t += " deg "; i += 1; continue; }          // °
    if (starts("\xC3\x97")) { t += " x "; i += 1; continue; }            // ×
    if (starts("\xE2\x80\x99") || starts("\xE2\x80\x98")) { t += "'"; i += 2; continue; }
    if (starts("\xE2\x80\x9C") || starts("\xE2\x80\x9D")) { t += "\""; i += 2; continue; }
    if (starts("\xE2\x80\x93") || starts("\xE2\x80\x94")) { t += " - "; i += 2; continue; }
    t.push_back(' ');
  }

  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < t.size()) {
    const char c = t[i];
    // Scientific notation is one number: "9e1" is 90, never 9 and a word "e1".
    if (std::isdigit(static_cast<unsigned char>(c)) && (i == 0 || (!is_word_char(t[i - 1]) && t[i - 1] != '.'))) {
      if (const std::size_t n = scientific_at(t, i); n > 0) {
        out.push_back(scientific_as_decimal(t.substr(i, n)));
        i += n;
        continue;
      }
    }
    if (is_word_char(c)) {
      std::size_t j = i;
      while (j < t.size() &&
             (is_word_char(t[j]) ||
              (t[j] == '.' && j + 1 < t.size() && j > i &&
               std::isdigit(static_cast<unsigned char>(t[j + 1])) &&
               (std::isdigit(static_cast<unsigned char>(t[j - 1])) || t[j - 1] == '_' ||
                std::isalpha(static_cast<unsigned char>(t[j - 1])))) ||
              (t[j] == '-' && j + 1 < t.size() && is_word_char(t[j + 1]) &&
               std::isalpha(static_cast<unsigned char>(t[j - 1]))))) {
        ++j;
      }
      std::string run = t.substr(i, j - i);
      if (run.size() > 5 && run.ends_with("-ish")) run.resize(run.size() - 4);  // "blue-ish": the colour it leans to
      // "reddish-brown", "greenish-blue": a shade of the last colour, which is the one meant
      if (const std::size_t h = run.find("ish-"); h != std::string::npos && h > 2 && run.find('-', h + 4) == std::string::npos)
        run = run.substr(h + 4);
      // Hyphenated words are split ("twenty-five", "counter-clockwise").
      std::size_t start = 0;
      for (std::size_t k = 0; k <= run.size(); ++k) {
        if (k == run.size() || run[k] == '-') {
          push_run(run.substr(start, k - start), out);
          start = k + 1;
        }
      }
      i = j;
      continue;
    }
    if (c == '.' && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1])) &&
        (i == 0 || !is_word_char(t[i - 1]))) {
      // ".5" -> "0.5"
      std::size_t j = i + 1;
      while (j < t.size() && std::isdigit(static_cast<unsigned char>(t[j]))) ++j;
      out.push_back("0" + t.substr(i, j - i));
      i = j;
      continue;
    }
    if (c == '-' && i + 1 < t.size() && std::isdigit(static_cast<unsigned char>(t[i + 1]))) {
      out.push_back("-");
      ++i;
      continue;
    }
    if (c == '\'' || c == '"') {
      const bool after_number = !out.empty() && is_decimal(out.back());
      if (after_number && c == '"') out.push_back("inch");
      else if (after_number && c == '\'' && !(i + 1 < t.size() && std::isalpha(static_cast<unsigned char>(t[i + 1]))))
        out.push_back("foot");
      else if (c == '\'' && i + 1 < t.size() && t[i + 1] == 's' &&
               (i + 2 >= t.size() || !is_word_char(t[i + 2]))) {
        out.push_back("'s");
        i += 2;
        continue;
      } else if (c == '\'' && i + 1 < t.size() && std::isalpha(static_cast<unsigned char>(t[i + 1]))) {
        // I'd, don't, you're: keep the clitic as its own token.
        std::size_t j = i + 1;
        while (j < t.size() && std::isalpha(static_cast<unsigned char>(t[j]))) ++j;
        out.push_back(t.substr(i, j - i));
        i = j;
        continue;
      }
      ++i;
      continue;
    }
    if (c == '@') {
      out.push_back("at");  // "@ 200 c/c"
      ++i;
      continue;
    }
    if (c == ',' || c == '.' || c == '?' || c == '!' || c == ';' || c == ':' || c == '(' ||
        c == ')' || c == '[' || c == ']' || c == '=' || c == '#' || c == '/' || c == '+' ||
        c == '&' || c == '{' || c == '}' || c == '<' || c == '>') {
      std::string p(1, c);
      if (c == '{') p = "(";
      if (c == '}') p = ")";
      if (c == '<' || c == '>') p = "=";
      out.push_back(p);
    }
    ++i;
  }
  return out;
}

int edit_distance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

namespace {

int step_number(const std::string& t) {
  static const char* const kWords[] = {"one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
  for (int k = 0; k < 9; ++k) {
    if (t == kWords[k]) return k + 1;
  }
  if (t.size() == 1 && std::isdigit(static_cast<unsigned char>(t[0]))) return t[0] - '0';
  return 0;
}

bool is_step_mark(const std::string& t) { return t == "." || t == ")" || t == ":"; }

}  // namespace

std::string without_step_numbers(std::string_view text) {
  std::vector<std::string> toks = split_tokens(text);
  int next = 1;
  std::vector<std::size_t> spans;  // first and last token of each step's number
  for (std::size_t i = 0; i < toks.size(); ++i) {
    // "step one:", "step 2", or a bare "2." / "2)" at the start or after the words of a step
    const bool word = toks[i] == "step" && i + 1 < toks.size() && step_number(toks[i + 1]) == next;
    const std::size_t at = word ? i + 1 : i;
    if (!word && step_number(toks[i]) != next) continue;
    const bool marked = at + 1 < toks.size() && (is_step_mark(toks[at + 1]) || (word && toks[at + 1] == ","));
    if (!word && !marked) continue;
    if (!word && i > 0 && !is_punct(toks[i - 1]) && next == 1) continue;  // "put 1. 5 …"
    if (at + 1 + (marked ? 1 : 0) >= toks.size() || is_decimal(toks[at + 1 + (marked ? 1 : 0)])) continue;
    spans.push_back(i);
    spans.push_back(at + (marked ? 1 : 0));
    ++next;
    i = at;
  }
  if (next <= 2) return std::string(text);  // one number counts no steps
  std::string out;
  std::size_t s = 0;
  for (std::size_t i = 0; i < toks.size(); ++i) {
    if (s < spans.size() && i == spans[s]) {
      if (!out.empty()) out += " .";
      i = spans[s + 1];
      s += 2;
      continue;
    }
    if (!out.empty()) out += ' ';
    out += toks[i];
  }
  return out;
}

}  // namespace mortar::interpret::internal
