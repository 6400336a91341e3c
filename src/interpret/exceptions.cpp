#include "exceptions.hpp"

#include "lexicon.hpp"
#include "size_words.hpp"

#include <algorithm>
#include <cctype>

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

struct Token {
  std::string w;  // lower case, letters and digits only
  std::size_t begin, end;
  bool comma_after;
};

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
  return 0;
}

// The scene type a noun means, singular or plural ("cubes", "boxes", "blocks").
std::string type_of_noun(const SceneIndex& idx, const std::string& w) {
  for (const std::string& cand : {w, w.size() > 1 && w.back() == 's' ? w.substr(0, w.size() - 1) : w,
                                  w.size() > 2 && w.ends_with("es") ? w.substr(0, w.size() - 2) : w}) {
    const std::string t = idx.type_of_word(cand);
    if (!t.empty() && idx.is_movable_type(t)) return t;
  }
  return "";
}

struct Phrase {
  std::size_t first = 0, last = 0;  // tokens [first, last]
  std::size_t noun = 0;
  std::string type;
  int less = 0;                     // "all but two"
  std::vector<std::string> colours; // "except the red ones"
  int num = 0, den = 0;             // "two thirds of"
  std::vector<std::string> colours_kept;  // "half of the red bricks": of these colours only
  std::vector<std::string> names;         // "except brick_5": left out by name
  std::size_t lead_end = 0;               // "other than the green ones, …": where the sentence goes on
  std::optional<SizeWord> size_kept;      // "every small block except …": of that size only
};

// The colour some object of the scene has that the word says ("charcoal": black), or "".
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
      at(t, k, "besides")) {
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

// "other than the green ones, line up every block …": what is left out comes first, then the
// whole it is left out of.
std::optional<Phrase> leading_exception(const std::vector<Token>& t, const SceneIndex& idx) {
  std::size_t k = 0;
  Phrase p;
  if (!exception_word(t, k) || k >= t.size() || !read_left_out(idx, t, k, "", p) || p.less) return std::nullopt;
  if (!t[p.last].comma_after) return std::nullopt;
  const std::size_t after = p.last + 1;
  for (std::size_t i = after; i < t.size(); ++i) {
    if (!at(t, i, "all") && !at(t, i, "every")) continue;
    std::size_t j = i + 1;
    if (at(t, j, "of")) ++j;
    if (at(t, j, "the") || at(t, j, "these") || at(t, j, "those")) ++j;
    read_kept_colours(idx, t, j, p);
    if (j >= t.size() || (p.type = type_of_noun(idx, t[j].w)).empty()) return std::nullopt;
    p.first = i;
    p.noun = p.last = j;
    p.lead_end = after;
    return p;
  }
  return std::nullopt;
}

// "the blocks that are neither red nor blue", "bricks which are not red": the noun, then the
// colours the objects meant do not have.
std::optional<Phrase> negated_colours(const std::vector<Token>& t, const SceneIndex& idx) {
  for (std::size_t i = 0; i + 3 < t.size(); ++i) {
    Phrase p;
    if ((p.type = type_of_noun(idx, t[i].w)).empty()) continue;
    std::size_t k = i + 1;
    if (!(at(t, k, "that") || at(t, k, "which")) || !(at(t, k + 1, "are") || at(t, k + 1, "is"))) continue;
    k += 2;
    const bool neither = at(t, k, "neither");
    if (!neither && !at(t, k, "not")) continue;
    ++k;
    while (k < t.size() && is_colour(idx, t[k].w)) {
      p.colours.push_back(scene_colour(idx, t[k].w));
      p.last = k++;
      if (at(t, k, "nor") || at(t, k, "or") || at(t, k, "and")) ++k;
      else break;
    }
    if (p.colours.empty() || (neither && p.colours.size() < 2)) continue;
    p.noun = i;
    p.first = i > 0 && (at(t, i - 1, "the") || at(t, i - 1, "all")) ? i - 1 : i;
    if (p.first > 0 && at(t, p.first, "the") && at(t, p.first - 1, "all")) --p.first;
    return p;
  }
  return std::nullopt;
}

std::optional<Phrase> find_phrase(const std::vector<Token>& t, const SceneIndex& idx) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    Phrase p;
    p.first = i;
    std::size_t k = i + 1;
    // "the cubes other than the white one" reads as "all the cubes other than …"
    const bool after_all = i > 0 && (at(t, i - 1, "all") || at(t, i - 1, "every") ||
                                     (at(t, i - 1, "of") && i > 1 && (at(t, i - 2, "all") || at(t, i - 2, "each"))));
    const bool the_only = t[i].w == "the" && !after_all;
    if (t[i].w == "all" || t[i].w == "every" || the_only) {
      // "all but two of the bricks"
      std::size_t e = k;
      if (!the_only && exception_word(t, e) && e < t.size() && number(t[e].w) > 0) {
        p.less = number(t[e].w);
        std::size_t j = e + 1;
        if (at(t, j, "of")) ++j;
        if (at(t, j, "the") || at(t, j, "these") || at(t, j, "those")) ++j;
        read_kept_colours(idx, t, j, p);
        if (j < t.size() && !(p.type = type_of_noun(idx, t[j].w)).empty()) {
          p.noun = p.last = j;
          return p;
        }
        continue;
      }
      if (!the_only && at(t, k, "of")) ++k;
      if (!the_only && (at(t, k, "the") || at(t, k, "these") || at(t, k, "those"))) ++k;
      if (k < t.size() && (p.size_kept = size_word(t[k].w))) ++k;
      read_kept_colours(idx, t, k, p);
      if (k >= t.size() || (p.type = type_of_noun(idx, t[k].w)).empty()) continue;
      p.noun = k;
      std::size_t x = k + 1;
      // "all the blocks on the shelf except …": where they lie may come first
      if ((at(t, x, "on") || at(t, x, "from") || at(t, x, "in") || at(t, x, "off")) && x + 1 < t.size()) {
        std::size_t y = x + 1;  // the support's first word
        if (at(t, y, "the")) ++y;
        for (std::size_t words = 1; words <= 2; ++words) {
          std::size_t z = y + words;
          if (exception_word(t, z)) {
            x = y + words;
            break;
          }
        }
      }
      if (!exception_word(t, x) || x >= t.size()) continue;
      if (read_left_out(idx, t, x, t[k].w, p)) return p;
      continue;
    }
    // "half the bricks", "two thirds of the bricks", "a quarter of the cubes"
    int num = 1;
    std::size_t f = i;
    if (number(t[i].w) > 0 || t[i].w == "a") {
      num = t[i].w == "a" ? 1 : number(t[i].w);
      ++f;
    }
    if (f >= t.size() || parts(t[f].w) == 0 || (f == i && t[i].w != "half")) continue;
    std::size_t j = f + 1;
    if (at(t, j, "of")) ++j;
    if (at(t, j, "the") || at(t, j, "these") || at(t, j, "those")) ++j;
    else if (!at(t, f + 1, "of")) continue;  // "half bricks" is no amount
    if (j + 1 < t.size() && is_colour(idx, t[j].w) && !type_of_noun(idx, t[j + 1].w).empty()) {
      p.colours_kept.push_back(scene_colour(idx, t[j].w));  // "half of the red bricks"
      ++j;
    }
    if (j >= t.size() || (p.type = type_of_noun(idx, t[j].w)).empty()) continue;
    p.num = num;
    p.den = parts(t[f].w);
    p.noun = p.last = j;
    return p;
  }
  return std::nullopt;
}

// The supply a phrase names after "of/on/off/from (the)" at token k, or "" (with k past it).
std::string support_after(const std::vector<Token>& t, std::size_t& k, const SceneIndex& idx) {
  if (!(at(t, k, "of") || at(t, k, "on") || at(t, k, "off") || at(t, k, "from") || at(t, k, "in"))) return "";
  std::size_t j = k + 1;
  if (at(t, j, "the")) ++j;
  if (j >= t.size()) return "";
  for (const auto& s : idx.supports()) {
    std::string lower;
    for (char c : s) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (t[j].w == lower) return k = j, s;
  }
  const std::string ty = idx.type_of_word(t[j].w);
  if (ty.empty() || idx.is_movable_type(ty)) return "";
  std::string found;
  for (const auto& s : idx.supports()) {
    if (idx.type_of(s) != ty) continue;
    if (!found.empty()) return "";  // two pallets: which one is for the sentence to say
    found = s;
  }
  if (!found.empty()) k = j;
  return found;
}

// A picked group: "every other brick (on the cart)", "every second block", "alternate bricks",
// "the top layer of the pallet", "the top layer bricks". `chosen` are the objects meant, `pool`
// all those they were chosen from (the others stay where they stand).
struct Picked {
  std::size_t first = 0, last = 0;
  std::string type, support;
  std::vector<std::string> pool, chosen;
};

std::vector<std::string> movables_on(const SceneIndex& idx, const std::string& type, const std::string& support) {
  std::vector<std::string> out;
  for (const auto& ty : idx.movable_types()) {
    if (!type.empty() && ty != type) continue;
    for (const auto& n : support.empty() ? idx.of_type(ty) : idx.on_support(ty, support)) out.push_back(n);
  }
  return out;
}

std::optional<Picked> top_layer(const std::vector<Token>& t, std::size_t i, const SceneIndex& idx) {
  // "the top layer / row / course of the pallet", "the top layer bricks", "the upper layer"
  if (!(at(t, i, "top") || at(t, i, "upper") || at(t, i, "uppermost"))) return std::nullopt;
  static const char* const kLayer[] = {"layer", "course", "row", "tier", "level"};
  bool layer = false;
  for (const char* w : kLayer) layer = layer || at(t, i + 1, w);
  if (!layer) return std::nullopt;
  // "the top course of the wall": the wall's own course, which continuing it completes
  for (std::size_t j = i + 2; j < i + 5 && j < t.size(); ++j) {
    if (at(t, j, "wall") || at(t, j, "tower")) return std::nullopt;
  }
  Picked p;
  p.first = i > 0 && at(t, i - 1, "the") ? i - 1 : i;
  std::size_t k = i + 2;
  p.last = i + 1;
  if (k < t.size() && !(p.type = type_of_noun(idx, t[k].w)).empty()) p.last = k++;
  if (at(t, k, "of") && k + 1 < t.size() && !type_of_noun(idx, t[k + 1].w).empty()) {
    p.type = type_of_noun(idx, t[k + 1].w);  // "the top layer of bricks"
    p.last = k + 1;
    k += 2;
  }
  std::size_t s = k;
  p.support = support_after(t, s, idx);
  if (!p.support.empty()) p.last = s;
  p.pool = movables_on(idx, p.type, p.support);
  if (p.pool.empty()) return std::nullopt;
  double top = -1e9;
  for (const auto& n : p.pool) top = std::max(top, idx.scene().find(n)->box().top_z());
  for (const auto& n : p.pool) {
    if (idx.scene().find(n)->box().top_z() > top - 0.01) p.chosen.push_back(n);
  }
  if (p.type.empty()) p.type = idx.type_of(p.chosen.front());
  return p;
}

std::optional<Picked> alternation(const std::vector<Token>& t, std::size_t i, const SceneIndex& idx) {
  // "every other brick", "every second one", "alternate bricks", "every 2nd block"
  std::size_t k = i;
  if (at(t, i, "every") && (at(t, i + 1, "other") || at(t, i + 1, "second") || at(t, i + 1, "2nd"))) k = i + 2;
  else if (at(t, i, "alternate") || at(t, i, "alternating")) k = i + 1;
  else return std::nullopt;
  if (at(t, k, "one") && at(t, k + 1, "of")) k += 2;
  if (at(t, k, "the")) ++k;
  Picked p;
  p.first = i;
  if (k >= t.size() || (p.type = type_of_noun(idx, t[k].w)).empty()) return std::nullopt;
  p.last = k++;
  std::size_t s = k;
  p.support = support_after(t, s, idx);
  if (!p.support.empty()) p.last = s;
  p.pool = movables_on(idx, p.type, p.support);
  for (std::size_t n = 0; n < p.pool.size(); n += 2) p.chosen.push_back(p.pool[n]);
  if (p.chosen.empty()) return std::nullopt;
  return p;
}

std::optional<Counted> count_picked(std::string_view text, const std::vector<Token>& t, const SceneIndex& idx) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto p = top_layer(t, i, idx);
    if (!p) p = alternation(t, i, idx);
    if (!p) continue;
    Counted out;
    for (const auto& n : p->pool) {
      if (std::find(p->chosen.begin(), p->chosen.end(), n) == p->chosen.end()) out.exclude.push_back(n);
    }
    std::string noun = p->type + (p->chosen.size() == 1 ? "" : "s");
    if (!p->support.empty()) noun += " from " + p->support;
    out.text = std::string(text.substr(0, t[p->first].begin)) + std::to_string(p->chosen.size()) + " " + noun +
               std::string(text.substr(t[p->last].end));
    return out;
  }
  return std::nullopt;
}

}  // namespace

std::optional<Counted> count_exceptions(std::string_view text, const SceneIndex& idx) {
  const std::vector<Token> t = tokens(text);
  if (auto picked = count_picked(text, t, idx)) return picked;
  auto p = find_phrase(t, idx);
  if (!p) p = negated_colours(t, idx);
  if (!p) p = leading_exception(t, idx);
  if (!p) return std::nullopt;
  std::vector<std::string> pool = idx.of_type(p->type);
  if (!p->colours_kept.empty()) {
    std::erase_if(pool, [&](const std::string& n) {
      const scene::Object* o = idx.scene().find(n);
      return !o || std::find(p->colours_kept.begin(), p->colours_kept.end(), o->color) == p->colours_kept.end();
    });
  }
  std::vector<std::string> other_size;  // "every small block": the big ones stay where they stand
  if (p->size_kept) {
    const auto group = pick_by_size(idx.scene(), idx.of_type(p->type), *p->size_kept, 0);
    for (const auto& n : pool) {
      if (std::find(group.begin(), group.end(), n) == group.end()) other_size.push_back(n);
    }
    std::erase_if(pool, [&](const std::string& n) { return std::find(group.begin(), group.end(), n) == group.end(); });
  }
  Counted out;
  int count = static_cast<int>(pool.size()) - p->less;
  for (const auto& n : pool) {
    const scene::Object* o = idx.scene().find(n);
    const bool by_colour = o && std::find(p->colours.begin(), p->colours.end(), o->color) != p->colours.end();
    if (by_colour || std::find(p->names.begin(), p->names.end(), n) != p->names.end()) out.exclude.push_back(n);
  }
  count -= static_cast<int>(out.exclude.size());
  out.exclude.insert(out.exclude.end(), other_size.begin(), other_size.end());
  std::string noun = std::string(text.substr(t[p->noun].begin, t[p->noun].end - t[p->noun].begin));
  for (const auto& c : p->colours_kept) noun = c + " " + noun;
  if (p->den) {
    const int whole = static_cast<int>(pool.size()) * p->num;
    count = whole / p->den;
    if (whole % p->den != 0) {
      out.question = std::string(text.substr(t[p->first].begin, t[p->last].end - t[p->first].begin)) + " is not a whole number: there are " +
                     std::to_string(pool.size()) + " " + noun + ". How many should I use?";
      out.choices = {std::to_string(count), std::to_string(count + 1)};
      return out;
    }
  }
  if (count <= 0) {
    out.question = "There are only " + std::to_string(pool.size()) + " " + noun + ", so none would be left to use. How many should I use?";
    out.choices = {std::to_string(pool.size())};
    return out;
  }
  const std::size_t from = p->lead_end < t.size() && p->lead_end > 0 ? t[p->lead_end].begin : 0;
  out.text = std::string(text.substr(from, t[p->first].begin - from)) + std::to_string(count) + " " + noun +
             std::string(text.substr(t[p->last].end));
  return out;
}

namespace {

// Every task of the program leaves `exclude` alone: its names go to the task's `exclude`, and a
// left-out object in its `objects` is dropped, or, with `others` given, replaced by one of the
// same kind that the program does not use yet.
void exclude_from_tasks(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex* others) {
  if (exclude.empty()) return;
  auto left_out = [&](const std::string& n) { return std::find(exclude.begin(), exclude.end(), n) != exclude.end(); };
  auto fix = [&](json& program) {
    std::vector<std::string> used;  // every name the program already puts somewhere or builds on
    for (const auto& op : program) {
      for (const char* k : {"on_top_of", "next_to", "structure", "bottom", "top"}) {
        if (op.contains(k) && op[k].is_string()) used.push_back(op[k].get<std::string>());
      }
      for (const auto& n : op.value("objects", json::array())) used.push_back(n.get<std::string>());
    }
    for (auto& op : program) {
      const std::string name = op.value("op", "");
      if (name != "WALL" && name != "GRID" && name != "LINEAR" && name != "STACK" && name != "PLACE") continue;
      if (op.contains("objects")) {
        json kept = json::array();
        for (const auto& n : op["objects"]) {
          const std::string o = n.get<std::string>();
          if (!left_out(o)) {
            kept.push_back(o);
            continue;
          }
          if (!others) continue;
          for (const auto& other : others->of_type(others->type_of(o))) {
            if (left_out(other) || std::find(used.begin(), used.end(), other) != used.end()) continue;
            kept.push_back(other);
            used.push_back(other);
            break;
          }
        }
        op["objects"] = kept;
      }
      json ex = op.value("exclude", json::array());
      for (const auto& n : exclude) ex.push_back(n);
      op["exclude"] = ex;
    }
  };
  fix(r.primitives);
  for (auto& rd : r.readings) fix(rd.primitives);
}

}  // namespace

// "all the cubes except the yellow one" counted 7 cubes: 7 others, the yellow one left out.
void add_exclusions(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex& idx) {
  exclude_from_tasks(r, exclude, &idx);
}

std::optional<std::string> standing_as_all(std::string_view text, const Context& ctx, const SceneIndex& idx) {
  if (!ctx.plan_tasks.empty()) return std::nullopt;
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    std::size_t k = i, first = i;
    std::string lead = "all the ";
    if (at(t, k, "respace") || (at(t, k, "space") && at(t, k + 1, "out"))) {
      // "respace the blocks along the back edge": the objects that stand, in a row again
      k += at(t, k, "space") ? 2 : 1;
      lead = "put all the ";
    } else if (at(t, k, "the")) {
      // "the (whole) row of blocks" with nothing planned: the ones that stand in one
      ++k;
      if (at(t, k, "whole") || at(t, k, "entire")) ++k;
      if (!(at(t, k, "row") || at(t, k, "line")) || !at(t, k + 1, "of")) continue;
      k += 2;
    } else {
      continue;
    }
    if (at(t, k, "the")) ++k;
    if (k >= t.size() || type_of_noun(idx, t[k].w).empty()) continue;
    std::string out = std::string(text.substr(0, t[first].begin)) + lead +
                      std::string(text.substr(t[k].begin, t[k].end - t[k].begin));
    if (lead.starts_with("put")) out += " in a row";
    return out + std::string(text.substr(t[k].end));
  }
  return std::nullopt;
}

namespace {

// "(the rest of the) small red (ones)": colour and size words from token k on, k past them.
void read_rest_modifiers(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k,
                         std::vector<std::string>& colours, std::optional<SizeWord>& size) {
  while (k < t.size()) {
    if (const auto sz = size_word(t[k].w)) size = sz;
    else if (is_colour(idx, t[k].w)) colours.push_back(scene_colour(idx, t[k].w));
    else break;
    ++k;
  }
}

}  // namespace

std::optional<Counted> rest_as_count(std::string_view text, const Context& ctx, const SceneIndex& idx) {
  if (ctx.plan_tasks.empty()) return std::nullopt;
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    // "the rest (of them / of the (small) bricks / ones)", "the remaining (red) ones / bricks",
    // "the other ones", "the others"
    if (!at(t, i, "the")) continue;
    std::size_t last = i + 1;
    std::string type;
    std::vector<std::string> colours;
    std::optional<SizeWord> size;
    auto noun_at = [&](std::size_t k) {
      if (k >= t.size()) return false;
      if (at(t, k, "ones")) return last = k, true;
      if (!(type = type_of_noun(idx, t[k].w)).empty()) return last = k, true;
      return false;
    };
    if (at(t, i + 1, "rest")) {
      if (at(t, i + 2, "of") && at(t, i + 3, "them")) last = i + 3;
      else if (at(t, i + 2, "of") && at(t, i + 3, "the")) {
        std::size_t k = i + 4;
        read_rest_modifiers(idx, t, k, colours, size);
        if (!noun_at(k)) continue;
      }
    } else if (at(t, i + 1, "remaining") || at(t, i + 1, "leftover") || at(t, i + 1, "other")) {
      std::size_t k = i + 2;
      read_rest_modifiers(idx, t, k, colours, size);
      if (!noun_at(k)) continue;
      if (at(t, i + 1, "other") && !at(t, k, "ones") && (k >= t.size() || t[k].w.back() != 's')) continue;
    } else if (at(t, i + 1, "others")) {
      last = i + 1;
    } else {
      continue;
    }
    const PlannedTask& before = ctx.plan_tasks.back();
    if (type.empty() && !before.objects.empty()) type = idx.type_of(before.objects.front());
    if (type.empty()) return std::nullopt;
    std::vector<std::string> used;
    for (const auto& pt : ctx.plan_tasks) used.insert(used.end(), pt.objects.begin(), pt.objects.end());
    // rearranged where they stood: the others standing there are the rest
    const bool in_place = !before.target.empty() && std::any_of(before.objects.begin(), before.objects.end(),
        [&](const std::string& n) { return idx.scene().rests_on(n, before.target); });
    const auto of_type = idx.of_type(type);
    const auto sized = size ? pick_by_size(idx.scene(), of_type, *size, 0) : of_type;
    Counted out;
    int left = 0;
    for (const auto& n : of_type) {
      if (std::find(used.begin(), used.end(), n) != used.end()) continue;
      const bool there = !in_place && !before.target.empty() && idx.scene().rests_on(n, before.target);
      const auto* o = idx.scene().find(n);
      const bool picked = std::find(sized.begin(), sized.end(), n) != sized.end() &&
                          (colours.empty() || std::find(colours.begin(), colours.end(), o->color) != colours.end());
      if (there) continue;  // already there
      if (!picked) {
        out.exclude.push_back(n);
        continue;
      }
      ++left;
    }
    if (left == 0) return std::nullopt;
    std::string said;  // "the rest of the red bricks": "6 red bricks", the colour still says which
    for (const auto& c : colours) said += c + " ";
    out.text = std::string(text.substr(0, t[i].begin)) + std::to_string(left) + " " + said + type +
               (left == 1 ? "" : "s") + std::string(text.substr(t[last].end));
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal

namespace mortar::interpret::internal {

std::optional<Counted> left_alone(std::string_view text, const SceneIndex& idx) {
  const std::vector<Token> t = tokens(text);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    // "…, not the green", "… but not the red ones", "…, leave the red one where it is"
    const bool after_break = t[k - 1].comma_after || at(t, k - 1, "but") || at(t, k - 1, "and");
    const bool lead = at(t, k, "not") || at(t, k, "leave") || at(t, k, "keep") || at(t, k, "without");
    if (!after_break || !lead) continue;
    Phrase p;
    std::size_t j = k + 1;
    if (!read_left_out(idx, t, j, "", p) || p.less) continue;
    std::size_t e = p.last + 1;
    if (at(t, e, "where") && (at(t, e + 1, "it") || at(t, e + 1, "they")) &&
        (at(t, e + 2, "is") || at(t, e + 2, "are") || at(t, e + 2, "stands") || at(t, e + 2, "stand")))
      e += 3;
    else if (at(t, e, "in") && at(t, e + 1, "place")) e += 2;
    else if (at(t, e, "alone") || at(t, e, "there") || at(t, e, "out")) e += 1;
    if (at(t, k, "leave") && e == p.last + 1) continue;  // "leave the red one on table 2" is a task
    if (e < t.size() && !t[e - 1].comma_after && !at(t, e, "and")) continue;
    Counted out;
    for (const auto& o : idx.scene().objects()) {
      if (!idx.is_movable_type(idx.type_of(o.name))) continue;
      const bool by_colour = std::find(p.colours.begin(), p.colours.end(), o.color) != p.colours.end();
      if (by_colour || std::find(p.names.begin(), p.names.end(), o.name) != p.names.end()) out.exclude.push_back(o.name);
    }
    if (out.exclude.empty()) return std::nullopt;
    std::size_t cut = at(t, k - 1, "but") || at(t, k - 1, "and") ? t[k - 1].begin : t[k - 1].end;
    out.text = std::string(text.substr(0, cut)) + (e < t.size() ? " " + std::string(text.substr(t[e].begin)) : "");
    return out;
  }
  return std::nullopt;
}

// "…, leave the red one where it is": the red one is dropped and nothing takes its place.
void leave_out(Interpretation& r, const std::vector<std::string>& exclude) { exclude_from_tasks(r, exclude, nullptr); }

}  // namespace mortar::interpret::internal
