#include "site_shorthand.hpp"

#include <cctype>
#include <vector>

#include "lexicon.hpp"
#include "numbers.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

using Tokens = std::vector<std::string>;

bool digits(std::string_view s) {
  if (s.empty()) return false;
  for (const char c : s) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

bool number_token(const std::string& t) { return is_decimal(t) || number_word(t).has_value(); }

bool spacing_noun(const std::string& t) {
  return t == "gap" || t == "gaps" || t == "apart" || t == "spacing" || t == "centres" || t == "centers";
}

// "beams x3", "bricks x 4": the count said after the noun goes before it.
bool count_after_noun(Tokens& t, std::size_t i) {
  std::string n;
  std::size_t len = 1;
  if (t[i].size() > 1 && t[i][0] == 'x' && digits(t[i].substr(1))) n = t[i].substr(1);
  else if (t[i] == "x" && i + 1 < t.size() && digits(t[i + 1])) n = t[i + 1], len = 2;
  if (n.empty() || i == 0) return false;
  const std::string& noun = t[i - 1];
  // "2 crs x 3", "3 x 4": a size, both numbers said
  if (number_token(noun) || canonical(noun) == "layer" || noun.size() < 3 || !std::isalpha(static_cast<unsigned char>(noun[0])))
    return false;
  if (i >= 2 && number_token(t[i - 2])) return false;
  t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(i + len));
  t.insert(t.begin() + static_cast<long>(i - 1), n);
  return true;
}

// "col +2 blks", "tower + 3": two more of them on the structure named before the sign.
bool plus_count(Tokens& t, std::size_t i) {
  if (t[i] != "+" || i == 0 || i + 1 >= t.size() || !number_token(t[i + 1])) return false;
  Tokens out = {"add", t[i + 1], "more"};
  for (std::size_t k = i + 2; k < t.size(); ++k) out.push_back(t[k]);
  out.push_back("to");
  out.push_back("the");
  for (std::size_t k = 0; k < i; ++k) out.push_back(t[k]);
  t = out;
  return true;
}

// "150 gaps", "400 apart": a bare spacing of ten or more is millimetres, as on a drawing.
bool bare_spacing(Tokens& t, std::size_t i) {
  if (i + 1 >= t.size() || !digits(t[i]) || std::stoi(t[i]) < 10 || !spacing_noun(t[i + 1])) return false;
  if (i > 0 && (t[i - 1] == "x" || t[i - 1] == "by")) return false;
  t.insert(t.begin() + static_cast<long>(i + 1), "mm");
  return true;
}

// "gap 10 centimetre", "spacing 5 cm": the length said after the noun.
bool length_after_noun(Tokens& t, std::size_t i) {
  if (!(t[i] == "gap" || t[i] == "gaps" || t[i] == "spacing") || i + 2 >= t.size() || !is_decimal(t[i + 1]) ||
      !unit_metres(canonical(t[i + 2])))
    return false;
  if (i > 0 && (is_decimal(t[i - 1]) || unit_metres(canonical(t[i - 1])))) return false;  // "10 mm gap 5 …"
  t.insert(t.begin() + static_cast<long>(i + 1), "of");
  return true;
}

// "butt-jointed", "butt joints": laid end to end, touching.
bool butt_joints(Tokens& t, std::size_t i) {
  if (t[i] != "butt" || i + 1 >= t.size()) return false;
  const std::string& n = t[i + 1];
  if (n != "jointed" && n != "joint" && n != "joints" && n != "joined" && n != "jointing") return false;
  t[i] = "end to end";
  t[i + 1] = "touching";
  return true;
}

}  // namespace

std::string without_shorthand(std::string_view text) {
  Tokens t = split_tokens(text);
  bool changed = false;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (count_after_noun(t, i) || plus_count(t, i) || bare_spacing(t, i) || length_after_noun(t, i) ||
        butt_joints(t, i))
      changed = true;
  }
  if (!changed) return std::string(text);
  std::string out;
  for (const auto& w : t) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace mortar::interpret::internal
