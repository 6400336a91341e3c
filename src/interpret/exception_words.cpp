#include "exception_words.hpp"

#include "lexicon.hpp"

#include <algorithm>
#include <cctype>

namespace mortar::interpret::internal::exception_words {

std::vector<Token> tokens(std::string_view text) {
  std::vector<Token> out;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    const std::size_t b = i;
    while (i < text.size() && !std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (b == i) break;
    std::string w;
    std::size_t e = b;
    for (std::size_t k = b; k < i; ++k) {
      const char c = text[k];
      if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
        w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        e = k + 1;
      }
    }
    out.push_back({w, b, e, text.substr(b, i - b).find(',') != std::string_view::npos});
  }
  return out;
}

int number(const std::string& w) {
  static const char* const kWords[] = {"zero", "one", "two", "three", "four", "five", "six",
                                       "seven", "eight", "nine", "ten", "eleven", "twelve"};
  for (int k = 0; k < 13; ++k) {
    if (w == kWords[k]) return k;
  }
  if (!w.empty() && w.size() < 4 && std::all_of(w.begin(), w.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return std::stoi(w);
  return -1;
}

int parts(const std::string& w) {
  if (w == "half" || w == "halves") return 2;
  if (w == "third" || w == "thirds") return 3;
  if (w == "quarter" || w == "quarters") return 4;
  if (w == "fifth" || w == "fifths") return 5;
  if (w == "percent") return 100;  // "50 percent of", "50% of" (fractions_in_words)
  return 0;
}

std::string type_of_noun(const SceneIndex& idx, const std::string& w) {
  for (const std::string& cand : {w, w.size() > 1 && w.back() == 's' ? w.substr(0, w.size() - 1) : w,
                                  w.size() > 2 && w.ends_with("es") ? w.substr(0, w.size() - 2) : w}) {
    const std::string t = idx.type_of_word(cand);
    if (!t.empty() && idx.is_movable_type(t)) return t;
  }
  return "";
}

std::string scene_colour(const SceneIndex& idx, const std::string& w) {
  const std::string c = canonical(w);
  for (const std::string& v : {w, c}) {
    for (const auto& o : idx.scene().objects()) {
      if (!v.empty() && !o.color.empty() && o.color == v) return v;
    }
  }
  // "charcoal": grey, else black, whichever the scene has
  for (const auto& v : alike_colours(w)) {
    for (const auto& o : idx.scene().objects()) {
      if (o.color == v && (shade_of_first(w) || alike_colours(w).size() == 1)) return v;
    }
  }
  return "";
}
bool is_colour(const SceneIndex& idx, const std::string& w) { return !scene_colour(idx, w).empty(); }

bool at(const std::vector<Token>& t, std::size_t i, std::string_view w) { return i < t.size() && t[i].w == w; }

// "(all the) red (bricks)", "(every) red and blue (block)": colours before the noun at k, which
// keep only those; k ends on the noun when there is one after them.
void read_kept_colours(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k, Phrase& p) {
  std::size_t j = k;
  std::vector<std::string> found;
  while (j < t.size() && is_colour(idx, t[j].w)) {
    found.push_back(scene_colour(idx, t[j].w));
    ++j;
    if ((at(t, j, "and") || at(t, j, "or")) && j + 1 < t.size() && is_colour(idx, t[j + 1].w)) ++j;
  }
  if (found.empty() || j >= t.size() || type_of_noun(idx, t[j].w).empty()) return;
  p.colours_kept.insert(p.colours_kept.end(), found.begin(), found.end());
  k = j;
}

bool exception_word(const std::vector<Token>& t, std::size_t& k) {
  if (at(t, k, "except") || at(t, k, "but") || at(t, k, "bar") || at(t, k, "save") || at(t, k, "excluding") ||
      at(t, k, "besides") || at(t, k, "minus")) {
    ++k;
    if (at(t, k, "for")) ++k;  // "except for"
    return true;
  }
  if ((at(t, k, "apart") && at(t, k + 1, "from")) || (at(t, k, "other") && at(t, k + 1, "than"))) {
    k += 2;
    return true;
  }
  return false;
}

// "the red one", "the black and the white ones", "two", "one of them": what is left out.
bool read_left_out(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k, const std::string& noun, Phrase& p) {
  if (const int n = number(t[k].w); n > 0 && !at(t, k + 1, "of") && !at(t, k + 1, "the")) {
    p.less = n;
    if (at(t, k + 1, "ones") || at(t, k + 1, noun)) ++k;
    p.last = k;
    return true;
  }
  if (const int n = number(t[k].w); n > 0 && at(t, k + 1, "of") && at(t, k + 2, "them")) {
    p.less = n;
    p.last = k + 2;
    return true;
  }
  std::size_t j = k;
  while (j < t.size()) {
    if (at(t, j, "the")) ++j;
    if (j < t.size() && p.colours.empty() && p.names.empty() && size_word(t[j].w)) {
      p.size_left = size_word(t[j].w);  // "apart from the big ones", "except the smallest one"
      p.last = j++;
      if (at(t, j, "one") || at(t, j, "ones") || at(t, j, noun)) p.last = j;
      return true;
    }
    if (j < t.size() && t[j].w.find('_') != std::string::npos && idx.scene().find(t[j].w)) {
      p.names.push_back(idx.scene().find(t[j].w)->name);  // "except brick_5 (and brick_7)"
      p.last = j++;
      if (at(t, j, "and") || at(t, j, "or")) ++j;
      else if (!t[p.last].comma_after) break;
      continue;
    }
    if (j >= t.size() || !is_colour(idx, t[j].w)) break;
    p.colours.push_back(scene_colour(idx, t[j].w));
    p.last = j;
    ++j;
    if (at(t, j, "one") || at(t, j, "ones") || at(t, j, noun)) p.last = j++;
    if (t[p.last].comma_after && !at(t, j, "and") && !at(t, j, "or") && !(j < t.size() && (at(t, j, "the") || is_colour(idx, t[j].w))))
      break;
    if (at(t, j, "and") || at(t, j, "or")) ++j;
    else if (!t[p.last].comma_after) break;
  }
  return !p.colours.empty() || !p.names.empty();
}

std::string fractions_in_words(std::string_view text) {
  static const char* const kParts[] = {"", "", "half", "thirds", "quarters", "fifths"};
  std::string out;
  std::size_t i = 0;
  auto digits = [&](std::size_t k) {
    std::size_t e = k;
    while (e < text.size() && std::isdigit(static_cast<unsigned char>(text[e]))) ++e;
    return e;
  };
  while (i < text.size()) {
    const bool starts = std::isdigit(static_cast<unsigned char>(text[i])) && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])));
    const std::size_t e = starts ? digits(i) : i;
    if (e > i && e - i <= 3) {
      const std::string num(text.substr(i, e - i));
      // "2/3", "1/2": the parts said in words
      if (e + 1 < text.size() && text[e] == '/') {
        const std::size_t e2 = digits(e + 1);
        const int den = e2 - e - 1 == 1 ? text[e + 1] - '0' : 0;
        if (den >= 2 && den <= 5 && (e2 >= text.size() || !std::isalnum(static_cast<unsigned char>(text[e2])))) {
          out += num + " " + kParts[den];
          i = e2;
          continue;
        }
      }
      // "50%", "50 %"
      std::size_t p = e;
      while (p < text.size() && text[p] == ' ') ++p;
      if (p < text.size() && text[p] == '%') {
        out += num + " percent";
        i = p + 1;
        continue;
      }
    }
    out += text[i++];
  }
  return out;
}

}  // namespace mortar::interpret::internal::exception_words
