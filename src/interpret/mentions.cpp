#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "name_or_word.hpp"
#include "numbers.hpp"
#include "references.hpp"
#include "size_words.hpp"
#include "colour_groups.hpp"
#include "label_kind.hpp"
#include "positional.hpp"
#include "article_a.hpp"
#include "mortar/core/words.hpp"

// Mentions: which scene objects the words mean, read word by word: an exact name first, then
// name words and labels ("table 2", "the supply table"), "one" standing for a noun, a type
// word with its modifiers, pronouns. Scene names come before everything else, so an object
// called "Stack 1" is a name, not a verb.
namespace mortar::interpret::internal {

namespace {

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Canonical words of a phrase from the scene file (a name split at '_', or a label).
std::vector<std::string> phrase_words(std::string_view text) {
  std::string t = lower_case(text);
  for (char& c : t) {
    if (c == '_' || c == '-' || c == '.') c = ' ';
  }
  std::vector<std::string> out;
  for (const auto& tok : split_tokens(t)) {
    const std::string c = canonical(tok);
    // Phrase words keep their surface form except number words.
    if (auto n = number_word(tok)) {
      out.push_back(std::to_string(static_cast<long>(*n)));
    } else {
      out.push_back(c == "line" || c == "put" || c.empty() ? tok : (c == "stack" ? tok : tok));
    }
  }
  return out;
}


bool word_matches(const Word& w, const std::string& part) {
  if (w.is_num && is_decimal(part)) return std::fabs(w.num - std::stod(part)) < 1e-9;
  if (w.w == part || w.raw == part) return true;
  // Plural or canonical forms: "tables" vs "table".
  const std::string c = canonical(part);
  return !c.empty() && c == w.w && c != "put";
}

bool is_integer(const Word& w) {
  return w.is_num && w.num >= 0 && w.num == std::floor(w.num) && w.num < 100000;
}


// Phrases of every object: its name words and its label.
struct Phrase {
  std::vector<std::string> words;
  std::string name;
};

struct Finder {
  Finder(const Sentence& sentence, const SceneIndex& idx);
  std::string word_at(std::size_t k) const { return k < w.size() ? w[k].w : ""; }
  // True when a name or label of two or more words ("left pallet", "row A") starts at word k.
  bool name_phrase_at(std::size_t k) const;
  // "bricks 1 to 4", "blocks A through D": after the first name at j, the names up to the last;
  // returns the index past the range (j when there is none).
  std::size_t name_range(Mention& m, std::size_t j) const;
  // "block E" when the blocks are lettered A to D: the letter names none of them.
  bool missing_letter(Mention& m, std::size_t i, const std::string& type) const;
  // "the B block": the lettered object of that kind (or none, when no block has that letter).
  bool letter_before(Mention& m, std::size_t i, const std::string& type) const;
  // Modifiers before a noun at `head`: ordinal, count, colour/material/label adjectives.
  void modifiers(Mention& m, std::size_t head, const std::string& type);
  bool row_or_colour_word(Mention& m, std::size_t head, const std::string& type, std::size_t& b,
                          std::vector<std::string>& names, std::vector<std::string>& pos_keys, bool& attr_filtered);
  // Each reads one word before the noun (at b - 1) and moves b past it when it takes it.
  bool attribute_word(Mention& m, std::size_t head, const std::string& type, std::size_t& b,
                      std::vector<std::string>& names, bool& attr_filtered);
  enum class Step { kTaken, kStop, kNone };
  Step count_word(Mention& m, std::size_t& b, std::vector<std::string>& names, const std::string& type);
  // After a type mention: "the brick on the left", "the one nearest to the robot".
  void postnominal(Mention& m);
  // Each reads a mention at word i (and moves i to its last word); false when there is none.
  bool exact_name(std::size_t& i);
  bool name_words(std::size_t& i);
  bool one_for_noun(std::size_t& i);
  bool type_word(std::size_t& i);
  bool pronoun(std::size_t& i);

  const std::vector<Word>& w;
  const SceneIndex& index;
  const scene::Scene& scene;
  std::vector<Phrase> phrases;
  std::vector<Mention> out;
};

Finder::Finder(const Sentence& sentence, const SceneIndex& idx)
    : w(sentence.words), index(idx), scene(idx.scene()) {
  for (const auto& o : scene.objects()) {
    phrases.push_back({phrase_words(o.name), o.name});
    if (!o.label.empty()) phrases.push_back({phrase_words(o.label), o.name});
  }
}

namespace {

// Words before a support's name: "from stack 2", "on table 3".
bool is_place_word(const std::string& w) {
  return w == "from" || w == "on" || w == "onto" || w == "off" || w == "of" || w == "to" || w == "in" || w == "into" ||
         w == "at" || w == "the";
}

// The last word of a name as a rank: "brick_3" 3, "block_C" 3; 0 when it is neither.
int name_rank(const std::string& last) {
  if (is_decimal(last) && last.find('.') == std::string::npos && last.size() < 5) return std::stoi(last);
  if (last.size() == 1 && std::isalpha(static_cast<unsigned char>(last[0]))) return std::tolower(last[0]) - 'a' + 1;
  return 0;
}

}  // namespace

std::size_t Finder::name_range(Mention& m, std::size_t j) const {
  if (j >= w.size()) return j;
  const std::string& r = w[j].raw;
  // "bricks 2-5" reads as 2 and -5
  const bool dash_number = w[j].is_num && w[j].num < 0 && std::floor(w[j].num) == w[j].num && !r.empty() && r[0] == '-';
  if (!dash_number && (j + 1 >= w.size() || !(r == "to" || r == "through" || r == "thru" || r == "till" ||
                                             r == "until" || r == "-")))
    return j;
  const auto first_words = phrase_words(m.names[0]);
  const int from = first_words.empty() ? 0 : name_rank(first_words.back());
  const Word& end_word = w[dash_number ? j : j + 1];
  int to = end_word.is_num ? (is_integer(end_word) ? static_cast<int>(end_word.num) : 0) : name_rank(end_word.raw);
  if (dash_number) to = static_cast<int>(-w[j].num), --j;
  if (from == 0 || to <= from || to - from > 50) return j;
  // "move brick 1 to 4 cm left", "brick 2 to table 3": a length or a place, no range
  if (j + 2 < w.size() && (unit_metres(w[j + 2].w) || w[j + 2].w == "deg" || !index.type_of_word(w[j + 2].w).empty()))
    return j;
  const std::string type = index.type_of(m.names[0]);
  std::vector<std::string> range;
  for (const auto& n : index.of_type(type)) {
    const auto pw = phrase_words(n);
    if (pw.size() != first_words.size() || pw.empty()) continue;
    const int k = name_rank(pw.back());
    if (k >= from && k <= to && is_decimal(pw.back()) == is_decimal(first_words.back()))
      range.push_back(n);
  }
  if (range.size() < 2) return j;
  std::sort(range.begin(), range.end(), [&](const std::string& a, const std::string& b) {
    return name_rank(phrase_words(a).back()) < name_rank(phrase_words(b).back());
  });
  m.names = range;
  return j + 2;
}

bool Finder::missing_letter(Mention& m, std::size_t i, const std::string& type) const {
  if (i + 1 >= w.size() || w[i + 1].raw.size() != 1 || !std::isalpha(static_cast<unsigned char>(w[i + 1].raw[0])))
    return false;
  bool lettered = false;
  for (const auto& n : index.of_type(type)) {
    const auto pw = phrase_words(n);
    if (!pw.empty() && pw.back().size() == 1 && std::isalpha(static_cast<unsigned char>(pw.back()[0]))) lettered = true;
  }
  if (!lettered) return false;
  std::string letter(1, static_cast<char>(std::toupper(static_cast<unsigned char>(w[i + 1].raw[0]))));
  m.kind = Mention::Kind::kMissing;
  m.missing = type + " " + letter;
  m.names.clear();
  m.end = i + 2;
  return true;
}

bool Finder::letter_before(Mention& m, std::size_t i, const std::string& type) const {
  if (i < 2 || w[i - 2].w != "the" || w[i - 1].raw.size() != 1 || !std::isalpha(static_cast<unsigned char>(w[i - 1].raw[0])))
    return false;
  const std::string letter(1, static_cast<char>(std::tolower(static_cast<unsigned char>(w[i - 1].raw[0]))));
  bool lettered = false;
  for (const auto& n : index.of_type(type)) {
    const auto pw = phrase_words(n);
    if (pw.empty() || pw.back().size() != 1 || !std::isalpha(static_cast<unsigned char>(pw.back()[0]))) continue;
    lettered = true;
    if (lower_case(pw.back()) == letter) m.names = {n};
  }
  if (!lettered) return false;
  m.kind = m.names.empty() ? Mention::Kind::kMissing : Mention::Kind::kObject;
  if (m.names.empty()) m.missing = type + " " + std::string(1, static_cast<char>(std::toupper(letter[0])));
  m.by_name = !m.names.empty();
  m.begin = i - 2;
  m.definite = true;
  m.plural = false;
  return true;
}

bool Finder::name_phrase_at(std::size_t k) const {
  for (const auto& ph : phrases) {
    if (ph.words.size() < 2 || k + ph.words.size() > w.size()) continue;
    bool all = true;
    for (std::size_t n = 0; n < ph.words.size() && all; ++n) all = word_matches(w[k + n], ph.words[n]);
    if (all) return true;
  }
  return false;
}

// Modifiers read before the attribute words: "the back-row cubes" (the objects of that row),
// "slate-coloured", a colour word between two the scene has ("magenta": purple or pink asks,
// one of them is that one). True when it took the word before `b`.
bool Finder::row_or_colour_word(Mention& m, std::size_t head, const std::string& type, std::size_t& b,
                                std::vector<std::string>& names, std::vector<std::string>& pos_keys,
                                bool& attr_filtered) {
  const Word& p = w[b - 1];
  // "the back-row cubes", "the four front-row blocks": the objects of that row
  if (p.w == "row" && b >= 2 && m.kind == Mention::Kind::kType && names.size() > 1 &&
      (w[b - 2].w == "front" || w[b - 2].w == "back")) {
    pos_keys.insert(pos_keys.begin(), w[b - 2].w);
    b -= 2;
    return true;
  }
  if (p.w == "coloured" && b >= 2) {  // "the slate-coloured bricks"
    --b;
    return true;
  }
  if (const auto between = alike_colours(p.raw); !between.empty() && !type.empty()) {
    // "magenta" with purple and pink blocks about: ask which; with only one of them, that one
    std::vector<std::string> keep, seen;
    for (const auto& n : names) {
      const std::string c = lower_case(scene.find(n)->color);
      if (c == p.raw || contains(between, c)) {
        keep.push_back(n);
        if (!contains(seen, c)) seen.push_back(c);
      }
    }
    if (seen.size() > 1 && shade_of_first(p.raw) && contains(seen, between[0])) {
      std::erase_if(keep, [&](const std::string& n) { return lower_case(scene.find(n)->color) != between[0]; });
      seen = {between[0]};
    }
    if (seen.size() == 1) {
      names = keep;
      attr_filtered = true;
    } else if (m.kind != Mention::Kind::kMissing) {
      m.kind = Mention::Kind::kMissing;
      m.missing = p.raw + " " + w[head].raw;
      m.choices = keep;
      names.clear();
    }
    --b;
    return true;
  }
  return false;
}

namespace {

// `names` narrowed to the `count` (default 1) darkest (shade +1) or palest (-1) by colour; ties
// at the cut stay, so a question can follow; names of unknown colour never count.
std::vector<std::string> by_shade(const scene::Scene& scene, std::vector<std::string> names, int shade, int count) {
  std::erase_if(names, [&](const std::string& n) { return lightness(scene.find(n)->color) < 0; });
  std::stable_sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
    return shade * lightness(scene.find(a)->color) < shade * lightness(scene.find(b)->color);
  });
  const std::size_t keep = static_cast<std::size_t>(std::max(count, 1));
  if (names.size() <= keep) return names;
  const int cut = lightness(scene.find(names[keep - 1])->color);
  std::vector<std::string> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k < keep || lightness(scene.find(names[k])->color) == cut) out.push_back(names[k]);
  }
  return out;
}

// `names` narrowed by a size word: small / big relative to every candidate of the kind (the
// colour picked among them stays picked), a superlative among `names` themselves.
std::vector<std::string> by_size(const scene::Scene& scene, const std::vector<std::string>& names,
                                 const std::vector<std::string>& candidates, SizeWord size, int count) {
  if (size == SizeWord::kSmallest || size == SizeWord::kBiggest) return pick_by_size(scene, names, size, count);
  const auto group = pick_by_size(scene, candidates, size, count);
  std::vector<std::string> out;
  for (const auto& n : names) {
    if (contains(group, n)) out.push_back(n);
  }
  return out;
}

}  // namespace

// A colour, material or label word before the noun narrows the mention to the objects that have
// it ("the red bricks", "crimson" as red); a colour none of them has makes it a missing mention.
bool Finder::attribute_word(Mention& m, std::size_t head, const std::string& type, std::size_t& b,
                            std::vector<std::string>& names, bool& attr_filtered) {
  const Word& p = w[b - 1];
  bool filtered = false;
  for (const char* attr : {"color", "material", "label"}) {
    std::vector<std::string> keep, alike;  // the word as said; a colour like it ("crimson": red)
    for (const auto& n : names) {
      const auto* o = scene.find(n);
      const std::string v = lower_case(std::string(attr) == "color" ? o->color
                                   : std::string(attr) == "material" ? o->material : o->label);
      std::vector<std::string> vw = phrase_words(v);
      if (contains(vw, p.raw)) keep.push_back(n);
      else if (contains(vw, p.w)) alike.push_back(n);
    }
    if (keep.empty()) keep = alike;
    if (!keep.empty() && p.w != type) {
      names = keep;
      filtered = true;
      attr_filtered = true;
      break;
    }
  }
  if (filtered) {
    --b;
    return true;
  }
  // A colour no object of this type has: "the purple block".
  static const char* const kColours[] = {"red", "blue", "green", "yellow", "orange", "purple",
                                         "violet", "pink", "black", "white", "grey", "gray",
                                         "brown", "beige", "tan", "cyan", "magenta"};
  bool colour = false;
  for (const char* c : kColours) colour = colour || p.w == c;
  if (colour && !type.empty() && m.kind != Mention::Kind::kMissing) {
    m.kind = Mention::Kind::kMissing;
    m.missing = p.raw + " " + w[head].raw;
    names.clear();
    --b;
    return true;
  }
  return false;
}

// Counts, ordinals, determiners and quantifiers before the noun: "the first five", "ten of the
// twelve", "both", "every single". kStop after an indefinite article, which ends the phrase.
Finder::Step Finder::count_word(Mention& m, std::size_t& b, std::vector<std::string>& names,
                                const std::string& type) {
  const Word& p = w[b - 1];
  if (index.type_of_word(p.w) == type && !type.empty()) {  // "timber beams"
    --b;
    return Step::kTaken;
  }
  if (is_integer(p) && m.count == 0) {
    m.count = static_cast<int>(p.num);
    --b;
    return Step::kTaken;
  }
  if (auto ord = ordinal_word(p.w); ord && *ord == 1 && m.count > 1 && m.kind == Mention::Kind::kType &&
                                    m.count <= static_cast<int>(names.size())) {
    names.resize(static_cast<std::size_t>(m.count));  // "the first five bricks": a group, in no order
    --b;
    return Step::kTaken;
  }
  if (auto ord = ordinal_word(p.w); ord && m.kind == Mention::Kind::kType) {
    if (*ord >= 1 && *ord <= static_cast<int>(names.size())) {
      names = {names[static_cast<std::size_t>(*ord - 1)]};
    } else {
      m.kind = Mention::Kind::kMissing;
      m.missing = "a " + p.raw + " " + type;
    }
    m.by_name = true;
    --b;
    if (m.kind == Mention::Kind::kType) m.kind = Mention::Kind::kObject;
    return Step::kTaken;
  }
  if (p.w == "last" && m.kind == Mention::Kind::kType && !names.empty()) {
    // "the last block", "the last two blocks"
    const std::size_t n = m.count > 1 && m.count <= static_cast<int>(names.size()) ? static_cast<std::size_t>(m.count) : 1;
    names.erase(names.begin(), names.end() - static_cast<std::ptrdiff_t>(n));
    m.kind = Mention::Kind::kObject;
    m.by_name = true;
    --b;
    return Step::kTaken;
  }
  if (p.w == "single" && b >= 2 && (w[b - 2].w == "every" || w[b - 2].w == "each")) {  // "every single cube"
    --b;
    return Step::kTaken;
  }
  if (p.w == "a" || p.w == "an" || p.w == "single" || p.w == "one") {
    if (m.count == 0) m.count = 1;
    --b;
    return Step::kStop;
  }
  if (p.w == "the" || p.w == "those" || p.w == "these" || p.w == "that" || p.w == "this") {
    m.definite = true;
    --b;
    return Step::kTaken;
  }
  const bool quantifier_of =
      p.w == "of" && b >= 2 &&
      (w[b - 2].w == "all" || w[b - 2].w == "each" || w[b - 2].w == "both" || w[b - 2].w == "some" ||
       w[b - 2].w == "rest" || w[b - 2].w == "any" || w[b - 2].w == "most" || w[b - 2].is_num);
  if (quantifier_of && is_integer(w[b - 2]) && m.count > 0 && w[b - 2].num < m.count) {
    m.count = static_cast<int>(w[b - 2].num);  // "ten of the twelve bricks": ten
    m.plural = true;
    b -= 2;
    return Step::kTaken;
  }
  if (p.w == "both" && m.count == 0) m.count = 2;  // "both white blocks": two of them
  if (p.w == "all" || p.w == "every" || p.w == "each" || p.w == "both" || quantifier_of ||
      p.w == "remaining" || p.w == "other") {
    if (p.w != "of") m.plural = true;
    --b;
    return Step::kTaken;
  }
  return Step::kNone;
}

void Finder::modifiers(Mention& m, std::size_t head, const std::string& type) {
  std::size_t b = head;
  std::vector<std::string> names = m.names;
  const std::vector<std::string> all_names = m.names;
  bool attr_filtered = false;
  std::vector<std::string> pos_keys;  // "leftmost", "the front left brick"
  std::optional<SizeWord> size_said;  // "the small ones", "the biggest block"
  int shade_said = 0;                 // "the darkest block" +1, "the palest" -1
  // Objects of the mention with an attribute word ("red"), or empty.
  auto with_attr = [&](const Word& p) {
    std::vector<std::string> keep;
    for (const auto& n : all_names) {
      const auto* o = scene.find(n);
      for (const std::string& v : {lower_case(o->color), lower_case(o->material), lower_case(o->label)}) {
        const auto vw = phrase_words(v);
        if (!v.empty() && (contains(vw, p.w) || contains(vw, p.raw)) && !contains(keep, n)) keep.push_back(n);
      }
    }
    return keep;
  };
  while (b > 0) {
    const Word& p = w[b - 1];
    // "the red, blue and green blocks": adjectives joined by commas and "and"/"or"
    if (attr_filtered && (p.w == "," || p.w == "and" || p.w == "or") && b >= 2 && p.w != type) {
      auto more = with_attr(w[b - 2]);
      if (!more.empty() && w[b - 2].w != type) {
        std::vector<std::string> merged;  // in scene order
        for (const auto& n : all_names) {
          if (contains(names, n) || contains(more, n)) merged.push_back(n);
        }
        names = merged;
        b -= 2;
        continue;
      }
    }
    // "the leftmost brick", "the front left block", "the closest table": a positional word
    // right before the noun (or before another modifier), read after a determiner.
    if (!m.definite && m.kind == Mention::Kind::kType && names.size() > 1) {
      const bool det_before = b >= 2 && (w[b - 2].w == "the" || w[b - 2].w == "that" || w[b - 2].w == "this" ||
                                         w[b - 2].w == "those" || w[b - 2].w == "these" ||
                                         !positional_key(w[b - 2], true).empty() || is_integer(w[b - 2]));
      const std::string key = positional_key(p, det_before);
      if (!key.empty()) {
        pos_keys.insert(pos_keys.begin(), key);
        --b;
        continue;
      }
    }
    if (row_or_colour_word(m, head, type, b, names, pos_keys, attr_filtered)) continue;
    if (const auto& group = colour_group(p.raw); !group.empty() && m.kind != Mention::Kind::kMissing) {
      // "the warm-coloured cubes": every one whose colour is in the group
      std::vector<std::string> keep;
      for (const auto& n : names) {
        if (in_colour_group(group, scene.find(n)->color)) keep.push_back(n);
      }
      if (!keep.empty()) {
        names = keep;
        attr_filtered = true;
        --b;
        continue;
      }
    }
    if (const int sh = shade_word(p.raw); sh != 0 && m.kind != Mention::Kind::kMissing && shade_said == 0) {
      shade_said = sh;  // "the darkest block": applied below, with the count
      --b;
      continue;
    }
    if (const auto sz = size_word(p.raw); sz && m.kind != Mention::Kind::kMissing && !size_said) {
      size_said = sz;  // applied below, once the count before it is read ("the two biggest")
      --b;
      continue;
    }
    if (attribute_word(m, head, type, b, names, attr_filtered)) continue;
    const Step step = count_word(m, b, names, type);
    if (step == Step::kTaken) continue;
    if (step == Step::kStop) break;
    break;
  }
  m.begin = b;
  if (size_said) names = by_size(scene, names, all_names, *size_said, m.count);
  if (shade_said != 0) names = by_shade(scene, names, shade_said, m.count);
  if (!pos_keys.empty()) {
    names = pick_extreme(scene, names, pos_keys, m.count);
    if (names.size() == 1 || (m.count > 1 && static_cast<int>(names.size()) == m.count)) {
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    }
  }
  m.names = names;
}

// After a type mention ending at `e`: "the brick on the left", "the block that is on the
// right", "the one nearest to the robot". Narrows the mention and takes the words in.
void Finder::postnominal(Mention& m) {
  if (m.kind != Mention::Kind::kType || m.names.size() < 2) return;
  std::size_t j = m.end;
  bool rel = false;
  if (word_at(j) == "that" || word_at(j) == "which") {
    if (word_at(j + 1) == "is" || word_at(j + 1) == "are" || w[j + 1 < w.size() ? j + 1 : j].raw == "s") {
      rel = true;
      j += 2;
    }
  } else if (j < w.size() && (w[j].raw == "that's" || w[j].raw == "thats")) {
    rel = true;
    ++j;
  } else if ((word_at(j) == "is" || word_at(j) == "are") && j + 1 < w.size() &&
             (w[j + 1].raw == "closest" || w[j + 1].raw == "nearest" || w[j + 1].raw == "farthest" ||
              w[j + 1].raw == "furthest") &&
             ((m.begin > 0 && (w[m.begin - 1].raw == "which" || w[m.begin - 1].raw == "what")) ||
              w[m.begin].raw == "which" || w[m.begin].raw == "what")) {
    // "which block is closest to the left edge?"
    rel = true;
    ++j;
  }
  std::vector<std::string> keys;
  std::size_t e = j;
  // "the cubes in the back row", "the four cubes of the front row"
  if ((word_at(j) == "in" || word_at(j) == "of" || word_at(j) == "on" || word_at(j) == "from") &&
      word_at(j + 1) == "the" && (word_at(j + 2) == "front" || word_at(j + 2) == "back") && word_at(j + 3) == "row") {
    m.names = pick_extreme(scene, m.names, {word_at(j + 2)}, m.count);
    m.kind = Mention::Kind::kObject;
    m.by_name = true;
    m.end = j + 4;
    return;
  }
  if (j < w.size() && (w[j].raw == "closest" || w[j].raw == "nearest" || w[j].raw == "farthest" ||
                       w[j].raw == "furthest")) {
    // "nearest (to) the robot", "closest to me"
    keys.push_back(positional_key(w[j], false));
    e = j + 1;
    std::size_t k = e;
    if (word_at(k) == "to" || word_at(k) == "from") ++k;
    if (word_at(k) == "the") ++k;
    if (word_at(k) == "robot" || word_at(k) == "me" || word_at(k) == "us" || word_at(k) == "you") e = k + 1;
    // "nearest the right edge (of the bench)": the extreme that way in the support's frame
    if (const std::string d = k < w.size() ? positional_key(w[k], true) : "";
        (d == "left" || d == "right" || d == "front" || d == "back") &&
        (word_at(k + 1) == "edge" || word_at(k + 1) == "side" || (k + 1 < w.size() && w[k + 1].raw == "end"))) {
      keys.back() = d;
      e = m.names.empty() ? k + 2 : past_support_words(scene, w, k + 2, m.names[0]);
    }
    rel = true;
  } else if (word_at(j) == "on" || word_at(j) == "at" || word_at(j) == "in" || word_at(j) == "to") {
    std::size_t k = j + 1;
    if (word_at(k) == "the") ++k;
    if (name_phrase_at(k)) return;  // "the bricks on the left pallet": a support's name, no position
    if (word_at(k) == "far" || w[k < w.size() ? k : 0].raw == "very") ++k;
    std::string fb, lr;
    for (int n = 0; n < 2 && k < w.size(); ++n) {
      const std::string d = positional_key(w[k], true);
      if ((d == "front" || d == "back") && fb.empty()) fb = d, ++k;
      else if ((d == "left" || d == "right") && lr.empty()) lr = d, ++k;
      else break;
    }
    if (fb.empty() && lr.empty()) return;
    if (word_at(k) == "side" || w[k < w.size() ? k : 0].raw == "end") ++k;
    // "on the left of brick 2", "on the left edge": a place, not which one
    if (word_at(k) == "of" || word_at(k) == "edge") return;
    const bool corner = word_at(k) == "corner";
    if (corner) ++k;
    if (word_at(j) == "to" && !rel) return;  // "to the left" is a direction
    bool later_place = false;
    for (std::size_t q = k; q < w.size(); ++q) {
      const std::string& x = w[q].w;
      if (x == "on" || x == "onto" || x == "to" || x == "into" || x == "next" || x == "beside" || x == "behind" ||
          x == "atop" || x == "over" || x == "above")
        later_place = true;
    }
    const bool ambiguous_one = m.definite && !m.plural && m.count == 0;
    if (word_at(k) == "half" && fb.empty() != lr.empty() && (rel || later_place || m.begin == 0)) {
      // "the blocks on the left half (of the table)": every one on that half of its support (what
      // opens the sentence is what it is about, no place)
      const std::string key = fb.empty() ? lr : fb;
      std::vector<std::string> kept;
      for (const auto& n : m.names) {
        if (positional_value(scene, n, key) < 0.0) kept.push_back(n);
      }
      if (kept.empty()) return;
      m.names = kept;
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
      m.end = past_support_words(scene, w, k + 1, m.names.front());
      return;
    }
    if (!rel && !later_place && !ambiguous_one) return;
    if (corner && !rel && !later_place) return;  // "stack the brick in the back left corner"
    if (!fb.empty()) keys.push_back(fb);
    if (!lr.empty()) keys.push_back(lr);
    e = k;
  }
  if (keys.empty()) return;
  m.names = pick_extreme(scene, m.names, keys, m.count);
  if (m.names.size() == 1 || (m.count > 1 && static_cast<int>(m.names.size()) == m.count)) {
    m.kind = Mention::Kind::kObject;
    m.by_name = true;
  }
  m.end = e;
}

// 1. an exact name
bool Finder::exact_name(std::size_t& i) {
  if (reads_as_article(w, i)) return false;  // "in a line" beside a block called A
  if (const auto* o = [&]() -> const scene::Object* {
        for (const auto& obj : scene.objects()) {
          if (lower_case(obj.name) == w[i].w) return &obj;
        }
        return nullptr;
      }()) {
    // "at the base of row A": a support called Base, said as a part of something, is the word
    if (i > 0 && w[i - 1].w == "the" && word_at(i + 1) == "of" && !index.is_movable_type(index.type_of(o->name)) &&
        o->name.find('_') == std::string::npos)
      return false;
    Mention m;
    m.kind = Mention::Kind::kObject;
    m.names = {o->name};
    m.begin = i;
    m.head = i;
    m.end = i + 1;
    m.by_name = true;
    modifiers(m, i, "");
    m.names = {o->name};
    // "the base table": the name, then the kind it is
    if (i + 1 < w.size() && !index.type_of_word(w[i + 1].w).empty() &&
        index.type_of_word(w[i + 1].w) == index.type_of(o->name) && !(i + 2 < w.size() && w[i + 2].is_num))
      m.end = i + 2;
    out.push_back(m);
    i = m.end - 1;
    return true;
  }
  return false;
}

// 2. name words or a label ("table 2", "assembly table", "supply table")
bool Finder::name_words(std::size_t& i) {
  std::size_t best_len = 0;
  std::vector<std::string> best_names;
  for (const auto& ph : phrases) {
    std::size_t k = 0, j = i;
    while (k < ph.words.size() && j < w.size()) {
      if ((w[j].w == "#" || w[j].raw == "number" || w[j].raw == "no" || w[j].raw == "nr" ||
           w[j].raw == "num") && k > 0 && is_decimal(ph.words[k]) && j + 1 < w.size() &&
          w[j + 1].is_num) {
        ++j;
        continue;
      }
      // "brick no. 4"
      if ((w[j].raw == "no" || w[j].raw == "nr" || w[j].raw == "num") && k > 0 && is_decimal(ph.words[k]) &&
          j + 2 < w.size() && w[j + 1].raw == "." && w[j + 2].is_num) {
        j += 2;
        continue;
      }
      if (!word_matches(w[j], ph.words[k])) break;
      ++k;
      ++j;
    }
    // "beams 1 inch", "beam 2 by 90": a number followed by a unit or "by N" is no name.
    const bool unit_after = j < w.size() && j > i && w[j - 1].is_num &&
                            (unit_metres(w[j].w) || w[j].w == "deg" || w[j].w == "in" ||
                             ((w[j].w == "by" || w[j].w == "x") && j + 1 < w.size() && w[j + 1].is_num &&
                              !(j + 2 < w.size() && (w[j + 2].w == "deg" || unit_metres(w[j + 2].w)))));
    if (unit_after && !(w[j].w == "by" || w[j].w == "x")) continue;
    if (j > i + 1 && one_as_pronoun(w, j - 1)) continue;  // "the red blocks one over the other"
    // "bricks 5 high", "a wall four high": a count, not a name
    if (j > i + 1 && count_not_name(w, i, j)) continue;
    // "stack 2 bricks on the shelf" beside a rack called Stack 2: the verb with a count; "from
    // stack 2" stays the rack's name
    if (j < w.size() && j > i + 1 && w[j - 1].is_num && index.is_movable_type(index.type_of_word(w[j].w)) &&
        !index.is_movable_type(index.type_of(ph.name)) && !(i > 0 && is_place_word(w[i - 1].w)))
      continue;
    if (k == ph.words.size() && ph.words.size() >= 2 && j - i >= best_len) {
      if (j - i > best_len) best_names.clear();
      best_len = j - i;
      if (!contains(best_names, ph.name)) best_names.push_back(ph.name);
    }
  }
  if (best_len > 0) {
    Mention m;
    m.kind = Mention::Kind::kObject;
    m.names = best_names;
    m.head = i + best_len - 1;
    m.end = i + best_len;
    m.name_begin = i;
    m.by_name = true;
    if (label_is_kind(index, best_names)) {
      // "three half blocks": a label all objects of a kind share names the kind, not a group
      as_kind(m, w, index.type_of(best_names[0]), best_names);
      modifiers(m, i, m.type);
      postnominal(m);
      out.push_back(m);
      i = m.end - 1;
      return true;
    }
    modifiers(m, i, "");
    m.names = best_names;
    // "bricks 1, 2 and 3": more numbers of the same type
    std::size_t j = m.end;
    const std::string type = index.type_of(best_names[0]);
    const bool plural_noun = w[i].raw.size() > 1 && w[i].raw.back() == 's';
    while (j < w.size()) {
      // the next number: after "," or "and", or right after ("bricks 4 5 and 6") a plural noun
      std::size_t at = 0;
      if (j + 1 < w.size() && (w[j].w == "," || w[j].w == "and") && is_integer(w[j + 1])) at = j + 1;
      else if (plural_noun && is_integer(w[j])) at = j;
      if (at == 0) break;
      // "table 2, 2 bricks per layer": a number before a noun or a unit counts, it names nothing
      if (at + 1 < w.size() && (!index.type_of_word(w[at + 1].w).empty() || unit_metres(w[at + 1].w) ||
                                w[at + 1].w == "deg" || w[at + 1].w == "layer" || w[at + 1].w == "row" ||
                                w[at + 1].w == "column" || w[at + 1].w == "per" || w[at + 1].w == "x" ||
                                w[at + 1].w == "by" || w[at + 1].w == "high" || w[at + 1].w == "tall"))
        break;
      bool found = false;
      for (const auto& n : index.of_type(type)) {
        const auto pw = phrase_words(n);
        if (!pw.empty() && is_decimal(pw.back()) && std::stod(pw.back()) == w[at].num && !contains(m.names, n)) {
          m.names.push_back(n);
          found = true;
        }
      }
      if (!found) break;
      j = at + 1;
    }
    if (best_names.size() == 1 && m.names.size() == 1) j = name_range(m, j);
    // "the row A table", "the tower 2 table": the name, then the kind it is
    if (best_names.size() == 1 && j < w.size() && !index.type_of_word(w[j].w).empty() &&
        index.type_of_word(w[j].w) == index.type_of(best_names[0]) && index.type_of_word(w[j - 1].w).empty() &&
        !(j + 1 < w.size() && w[j + 1].is_num))
      ++j;
    m.end = j;
    if (m.names.size() > 1 && best_names.size() == 1) m.plural = true;
    out.push_back(m);
    i = m.end - 1;
    return true;
  }
  return false;
}

// 3a. "one" standing for a noun: "the green one", "the other ones", "the second one"
bool Finder::one_for_noun(std::size_t& i) {
  // "the cool colours": a colour group with "colours" standing for the objects
  const bool group_noun = (w[i].raw == "colours" || w[i].raw == "colors") && i > 0 && !colour_group(w[i - 1].raw).empty();
  if ((w[i].raw == "one" || w[i].raw == "ones" || group_noun) && i > 0 &&
      !(i + 1 < w.size() && (!index.type_of_word(w[i + 1].w).empty() || unit_metres(w[i + 1].w) ||
                             w[i + 1].w == "deg" || w[i + 1].w == "of" || w[i + 1].w == "by" || w[i + 1].w == "x"))) {
    const Word& p = w[i - 1];
    bool adjective = p.w == "other" || p.w == "last" || p.w == "top" || p.w == "bottom" || p.raw == "another" ||
                     ordinal_word(p.w).has_value() || !positional_key(p, i >= 2 && w[i - 2].w == "the").empty();
    const bool plain_one = i >= 1 && (p.w == "the" || p.w == "that") && i + 1 < w.size() &&
                           (w[i + 1].w == "on" || w[i + 1].w == "at" || w[i + 1].w == "closest" ||
                            w[i + 1].raw == "nearest" || w[i + 1].raw == "closest" || w[i + 1].w == "that");
    adjective = adjective || plain_one;
    for (const auto& o : scene.objects()) {
      for (const std::string& v : {lower_case(o.color), lower_case(o.material), lower_case(o.label)}) {
        if (!v.empty() && contains(phrase_words(v), p.w)) adjective = true;
      }
    }
    static const char* const kColourWords[] = {"red", "blue", "green", "yellow", "orange", "purple", "black",
                                               "white", "grey", "gray", "brown", "pink"};
    for (const char* c : kColourWords) adjective = adjective || p.w == c;
    adjective = adjective || size_word(p.raw).has_value() || !colour_group(p.raw).empty();
    std::string type;
    for (auto it = out.rbegin(); it != out.rend() && type.empty(); ++it) {
      if (it->kind == Mention::Kind::kPronoun) continue;
      const std::string t = !it->type.empty() ? it->type : index.type_of(it->names.empty() ? "" : it->names[0]);
      if (index.is_movable_type(t)) type = t;
    }
    if (type.empty() && index.movable_types().size() == 1) type = index.movable_types()[0];
    if (type.empty()) {
      // "the blue one": the one movable kind with that colour, material or label
      std::vector<std::string> kinds;
      for (const auto& o : scene.objects()) {
        const std::string t = lower_case(o.type);
        if (!index.is_movable_type(t)) continue;
        for (const std::string& v : {lower_case(o.color), lower_case(o.material), lower_case(o.label)}) {
          if (!v.empty() && contains(phrase_words(v), p.w) && !contains(kinds, t)) kinds.push_back(t);
        }
      }
      if (kinds.size() == 1) type = kinds[0];
    }
    if (adjective && !type.empty()) {
      Mention m;
      m.kind = Mention::Kind::kType;
      m.head = i;
      m.end = i + 1;
      m.type = type;
      m.plural = w[i].raw == "ones" || group_noun;
      m.names = index.of_type(type);
      if (p.w == "top" || p.w == "bottom") {
        // the top / bottom one of a pile: the highest / lowest
        std::vector<std::string> ns = m.names;
        std::sort(ns.begin(), ns.end(), [&](const std::string& x, const std::string& y) {
          return scene.find(x)->X_WO.translation().z() < scene.find(y)->X_WO.translation().z();
        });
        if (!ns.empty()) m.names = {p.w == "top" ? ns.back() : ns.front()};
        m.kind = Mention::Kind::kObject;
        m.by_name = true;
        m.begin = i - 1;
        if (i >= 2 && (w[i - 2].w == "the" || w[i - 2].w == "that")) m.begin = i - 2, m.definite = true;
      } else {
        modifiers(m, i, type);
        if (plain_one) m.definite = true, m.begin = i - 1;
        postnominal(m);
        if (plain_one && m.kind == Mention::Kind::kType) return true;  // "the one" with nothing to pick by
      }
      out.push_back(m);
      i = m.end - 1;
      return true;
    }
  }
  return false;
}

// 3. a type word ("bricks", "the timber", "table 5", "table2")
bool Finder::type_word(std::size_t& i) {
  std::string word = w[i].w;
  long number = -1;
  std::size_t end = i + 1;
  {
    // "table2"
    std::size_t k = 0;
    while (k < word.size() && std::isalpha(static_cast<unsigned char>(word[k]))) ++k;
    if (k > 0 && k < word.size() && is_decimal(word.substr(k)) && word.find('.') == std::string::npos &&
        !index.type_of_word(word.substr(0, k)).empty()) {
      number = std::stol(word.substr(k));
      word = word.substr(0, k);
    }
  }
  std::string type = index.type_of_word(word);
  if (type.empty()) type = index.type_of_word(w[i].raw);
  if (!type.empty()) {
    // "timber beams": the first is an adjective of the second.
    if (i + 1 < w.size() && index.type_of_word(w[i + 1].w) == type) return true;
    // "the stack" in a timber scene is the rack; "stack them" is the verb: a type word that
    // is also a task word counts only after a determiner or before a number.
    if (word == "stack" || w[i].raw == "tower" || w[i].raw == "pile") {
      const bool det = i > 0 && (w[i - 1].w == "the" || w[i - 1].w == "that");
      // "stack 2" names a rack; "stack 3 beams" is the verb with a count.
      const bool num_after = i + 1 < w.size() && is_integer(w[i + 1]) &&
                             !(i + 2 < w.size() && index.is_movable_type(index.type_of_word(w[i + 2].w)));
      if (w[i].raw == "tower" || w[i].raw == "pile" || (!det && !num_after)) return true;
    }
    if (number < 0) {
      std::size_t j = i + 1;
      if (j < w.size() && (w[j].w == "#" || w[j].raw == "number" || w[j].raw == "no" ||
                           w[j].raw == "nr" || w[j].raw == "num") &&
          j + 1 < w.size() && is_integer(w[j + 1]))
        ++j;
      const bool count_after =
          j + 1 < w.size() && w[i].raw.size() > 1 && w[i].raw.back() == 's' &&
          (w[j + 1].w == "high" || w[j + 1].w == "tall" || w[j + 1].w == "long" || w[j + 1].w == "wide" ||
           w[j + 1].w == "deep" || w[j + 1].w == "per" || w[j + 1].w == "each" || w[j + 1].w == "layer" ||
           w[j + 1].w == "row" || w[j + 1].w == "column" || w[j + 1].w == "in" || w[j + 1].w == "by" ||
           w[j + 1].w == "x");
      if (j < w.size() && is_integer(w[j]) && !count_after && !one_as_pronoun(w, j) &&
          !(j + 1 < w.size() && (unit_metres(w[j + 1].w) || w[j + 1].w == "deg" ||
                                 index.is_movable_type(index.type_of_word(w[j + 1].w))))) {
        number = static_cast<long>(w[j].num);
        end = j + 1;
      }
    }
    Mention m;
    m.head = i;
    m.end = end;
    m.type = type;
    const std::string r = w[i].raw;
    m.plural = r.size() > 1 && r.back() == 's' && r != "glass";
    if (number >= 0) {
      // A numbered object that is not among the names.
      m.kind = Mention::Kind::kMissing;
      m.missing = SceneIndex::display(w[i].raw == word ? word : type, number);
      for (const auto& n : index.of_type(type)) {
        const auto pw = phrase_words(n);
        if (!pw.empty() && is_decimal(pw.back()) && std::stod(pw.back()) == static_cast<double>(number)) {
          m.kind = Mention::Kind::kObject;
          m.names = {n};
          m.by_name = true;
        }
      }
      modifiers(m, i, type);
    } else if (missing_letter(m, i, type)) {
      modifiers(m, i, type);
    } else if (letter_before(m, i, type)) {
    } else {
      m.kind = Mention::Kind::kType;
      m.names = index.of_type(type);
      modifiers(m, i, type);
      if (m.names.empty() && m.kind != Mention::Kind::kMissing) {
        m.kind = Mention::Kind::kMissing;
        m.missing = "the " + w[i].raw;
      }
    }
    if (m.count > 1) m.plural = true;
    // "a brick wall", "a block tower": the noun names the kind, "a" belongs to the structure
    if (end < w.size() && (w[end].w == "wall" || w[end].w == "grid" || w[end].w == "stack" ||
                           w[end].raw == "tower" || w[end].w == "row" || w[end].w == "line" ||
                           w[end].raw == "pile" || w[end].w == "column")) {
      m.count = 0;
      m.plural = true;
    }
    postnominal(m);
    out.push_back(m);
    i = m.end - 1;
    return true;
  }
  return false;
}

// 4. pronouns
bool Finder::pronoun(std::size_t& i) {
  const std::string& p = w[i].w;
  const bool all_alone = p == "all" && (i + 1 >= w.size() || w[i + 1].w != "the") &&
                         !(i + 1 < w.size() && !index.type_of_word(w[i + 1].w).empty()) &&
                         !(i + 1 < w.size() && w[i + 1].is_num);
  // "on top of that", "next to that": a place pronoun
  const bool that_place = p == "that" && i > 0 &&
                          (w[i - 1].w == "of" || w[i - 1].w == "on" || w[i - 1].w == "onto" || w[i - 1].w == "to" ||
                           w[i - 1].w == "beside") &&
                          (i + 1 >= w.size() || (index.type_of_word(w[i + 1].w).empty() && w[i + 1].raw != "one" &&
                                                 !w[i + 1].is_num));
  // "chuck 4 of them 2x4s": "them" before a noun points at nothing, the noun names them
  if (p == "them" && !index.type_of_word(word_at(i + 1)).empty()) return false;
  if (p == "it" || p == "them" || p == "they" || p == "everything" || all_alone || that_place ||
      ((p == "those" || p == "these") && index.type_of_word(word_at(i + 1)).empty()) ||
      (p == "lot" && i > 0 && w[i - 1].w == "the") ||
      ((p == "thing" || p == "arrangement" || p == "structure" || p == "layout" ||
        p == "piece" || p == "object" || p == "item" || p == "whole" || p == "pieces" ||
        p == "objects" || p == "items" || p == "things") &&
       i > 0 && (w[i - 1].w == "the" || w[i - 1].w == "whole" || w[i - 1].w == "all" ||
                 w[i - 1].w == "everything"))) {
    Mention m;
    m.kind = Mention::Kind::kPronoun;
    m.begin = i;
    m.head = i;
    m.end = i + 1;
    if (p == "all" && i + 2 < w.size() && w[i + 1].w == "of" &&
        (w[i + 2].w == "it" || w[i + 2].w == "them")) {
      m.end = i + 3;
    }
    m.plural = p != "it" && p != "that";
    if ((p == "those" || p == "these") && i + 1 < w.size() && w[i + 1].is_num) m.end = i + 2;  // "those two"
    out.push_back(m);
    i = m.end - 1;
    return true;
  }
  return false;
}

}  // namespace

std::vector<Mention> find_mentions(const Sentence& s, const SceneIndex& index) {
  Finder f(s, index);
  for (std::size_t i = 0; i < f.w.size(); ++i) {
    // the first reading that takes the word wins; the order is the precedence
    if (!f.exact_name(i) && !f.name_words(i) && !f.one_for_noun(i) && !f.type_word(i)) f.pronoun(i);
  }
  return f.out;
}

}  // namespace mortar::interpret::internal
