#include "exceptions.hpp"

#include "exception_words.hpp"
#include "picked_groups.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared words of this reader family

namespace {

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
    if (!(at(t, k, "that") || at(t, k, "which"))) continue;
    // "that are not", "which is neither", "that isn't", "that aren't"
    const bool contracted = at(t, k + 1, "isnt") || at(t, k + 1, "arent");
    if (!contracted && !(at(t, k + 1, "are") || at(t, k + 1, "is"))) continue;
    k += 2;
    const bool neither = !contracted && at(t, k, "neither");
    if (!contracted && !neither && !at(t, k, "not")) continue;
    if (!contracted) ++k;
    while (k < t.size() && is_colour(idx, t[k].w)) {
      p.colours.push_back(scene_colour(idx, t[k].w));
      p.last = k++;
      if (at(t, k, "nor") || at(t, k, "or") || at(t, k, "and")) ++k;
      else break;
    }
    if (p.colours.empty() || (neither && p.colours.size() < 2)) continue;
    p.noun = i;
    p.first = i > 0 && (at(t, i - 1, "the") || at(t, i - 1, "all") || at(t, i - 1, "every") || at(t, i - 1, "each")) ? i - 1 : i;
    if (p.first > 0 && at(t, p.first, "the") && at(t, p.first - 1, "all")) --p.first;
    return p;
  }
  return std::nullopt;
}

// "the non-red blocks", "all non red cubes": the objects without that colour.
std::optional<Phrase> non_colour(const std::vector<Token>& t, const SceneIndex& idx) {
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const bool joined = t[i].w.size() > 3 && t[i].w.starts_with("non") && is_colour(idx, t[i].w.substr(3));
    const bool apart = at(t, i, "non") && is_colour(idx, t[i + 1].w);
    if (!joined && !apart) continue;
    const std::size_t noun = joined ? i + 1 : i + 2;
    Phrase p;
    if (noun >= t.size() || (p.type = type_of_noun(idx, t[noun].w)).empty()) continue;
    p.colours.push_back(scene_colour(idx, joined ? t[i].w.substr(3) : t[i + 1].w));
    p.noun = p.last = noun;
    p.first = i > 0 && (at(t, i - 1, "the") || at(t, i - 1, "all") || at(t, i - 1, "every")) ? i - 1 : i;
    if (p.first > 0 && at(t, p.first, "the") && at(t, p.first - 1, "all")) --p.first;
    return p;
  }
  return std::nullopt;
}

// "put every block in the front half of the bench except the black one": a part of a surface
// between the noun and the exception is where they go when nothing after says where; it stays
// in the sentence read again. Any other place there says where they lie, and goes (as before).
std::string kept_place(std::string_view text, const std::vector<Token>& t, const Phrase& p) {
  if (p.place_end <= p.place_begin || p.place_end > t.size()) return "";
  bool part = false;
  for (std::size_t i = p.place_begin; i < p.place_end; ++i) {
    part = part || at(t, i, "half") || at(t, i, "corner") || at(t, i, "side") || at(t, i, "end") ||
           at(t, i, "middle") || at(t, i, "centre") || at(t, i, "center") || at(t, i, "edge");
  }
  if (!part || !(at(t, p.place_begin, "in") || at(t, p.place_begin, "on"))) return "";
  for (std::size_t i = p.last + 1; i < t.size(); ++i) {
    if (at(t, i, "on") || at(t, i, "onto") || at(t, i, "in") || at(t, i, "into") || at(t, i, "to") ||
        at(t, i, "at") || at(t, i, "along") || at(t, i, "beside") || at(t, i, "next"))
      return "";
  }
  const std::size_t b = t[p.place_begin].begin, e = t[p.place_end - 1].end;
  return " " + std::string(text.substr(b, e - b));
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
        // "on the shelf", "in the front half of the bench": up to six words of place
        for (std::size_t words = 1; words <= 6; ++words) {
          std::size_t z = y + words;
          if (exception_word(t, z)) {
            p.place_begin = x;
            p.place_end = x = y + words;
            break;
          }
          if (y + words < t.size() && t[y + words - 1].comma_after) break;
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

}  // namespace

std::optional<Counted> count_exceptions(std::string_view said, const SceneIndex& idx) {
  const std::string worded = fractions_in_words(said);
  const std::string_view text = worded;
  const std::vector<Token> t = tokens(text);
  if (auto picked = count_picked(text, t, idx)) return picked;
  auto p = find_phrase(t, idx);
  if (!p) p = negated_colours(t, idx);
  if (!p) p = non_colour(t, idx);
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
  const std::vector<std::string> sized = p->size_left ? pick_by_size(idx.scene(), pool, *p->size_left, 0)
                                                     : std::vector<std::string>{};
  for (const auto& n : pool) {
    const scene::Object* o = idx.scene().find(n);
    const bool by_colour = o && std::find(p->colours.begin(), p->colours.end(), o->color) != p->colours.end();
    const bool by_size = std::find(sized.begin(), sized.end(), n) != sized.end();
    if (by_colour || by_size || std::find(p->names.begin(), p->names.end(), n) != p->names.end()) out.exclude.push_back(n);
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
             kept_place(text, t, *p) + std::string(text.substr(t[p->last].end));
  return out;
}

}  // namespace mortar::interpret::internal
