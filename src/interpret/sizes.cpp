#include "sizes.hpp"

#include "spacing.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::interpret::internal {

bool is_whole(const Word& w) { return w.is_num && w.num >= 1 && w.num == std::floor(w.num) && w.num <= 10000; }

bool is_layer_word(const Analysis& a, std::size_t k, const std::string& op) {
  return a.at(k) == "layer" || (op == "WALL" && a.at(k) == "row");
}

namespace {

bool movable_noun(const Analysis& a, std::size_t k) {
  const std::string t = a.index->type_of_word(a.at(k));
  return !t.empty() && a.index->is_movable_type(t);
}

// A noun for a whole structure: "tower", "pile", "stack" (the noun, not a scene object), "wall".
bool structure_noun(const Analysis& a, std::size_t k) {
  if (k >= a.size() || a.in_mention[k]) return false;
  const std::string& r = a.raw(k);
  return a.at(k) == "wall" || a.at(k) == "stack" || r == "tower" || r == "towers" || r == "pile" || r == "piles" ||
         r == "heap" || r == "structure" || r == "structures";
}

// "one next to the other", "one by one", "one on top of another": "one" is no count.
bool one_as_pronoun(const Analysis& a, std::size_t i) {
  if (a.raw(i) != "one") return false;
  const std::string& n = a.at(i + 1);
  return n == "next" || n == "after" || n == "by" || n == "over" || n == "beside" || n == "behind" ||
         (n == "on" && (a.at(i + 2) == "top" || a.at(i + 2) == "another" || a.raw(i + 2) == "another")) ||
         n == "at" || (n == "in" && a.raw(i + 2) == "between");
}

struct Reader {
  const Analysis& a;
  const std::string& op;
  Sizes& c;
  std::vector<bool>& used;

  bool layer(std::size_t k) const { return is_layer_word(a, k, op); }

  // The words after the number (and any nouns of movable things right after it).
  bool read_pair(std::size_t i, int n) {
    if (!((a.at(i + 1) == "x" || a.at(i + 1) == "by") && i + 2 < a.size() && is_whole(a.w()[i + 2]))) return false;
    if (unit_metres(a.at(i + 3))) return false;  // "45 by 35 cm": an area, both lengths
    c.cross_a = n;
    c.cross_b = static_cast<int>(a.w()[i + 2].num);
    used[i + 2] = true;
    return true;
  }

  // "2 rows by 4", "3 courses by 4": the other dimension after a counted row or course.
  bool read_second_of_pair(std::size_t i, int n) {
    if (i < 2 || (a.at(i - 1) != "by" && a.at(i - 1) != "x")) return false;
    const std::string& w2 = a.at(i - 2);
    if (w2 == "row") return c.columns = c.columns ? c.columns : n, true;
    if (w2 == "column") return c.rows = c.rows ? c.rows : n, true;
    if (layer(i - 2)) return c.per_layer = c.per_layer ? c.per_layer : n, true;
    return false;
  }

  bool read_after(std::size_t i, int n) {
    std::size_t j = i + 1;
    bool noun = false;
    while (j < a.size() && (movable_noun(a, j) || a.at(j) == "single")) {
      noun = noun || movable_noun(a, j);
      ++j;
    }
    const std::string& nx = a.at(j);
    const std::string& nx2 = a.at(j + 1);
    // "4 bricks by 2 rows", "3 bricks x 2 layers": per layer by layers
    if (noun && op == "WALL" && (nx == "by" || nx == "x") && j + 1 < a.size() && is_whole(a.w()[j + 1]) &&
        layer(j + 2)) {
      c.per_layer = n;
      c.layers = static_cast<int>(a.w()[j + 1].num);
      used[j + 1] = true;
      return true;
    }
    // "3 bricks per course", "three bricks to a course", "3 in each layer", "4 on every row"
    const bool per_word = nx == "per" || nx == "each" || nx == "every" || nx == "a" || nx == "in" || nx == "on" ||
                          nx == "to";
    const bool joined = nx2 == "each" || nx2 == "every" || nx2 == "a" || nx2 == "the";
    if (per_word && (layer(j + 1) || (joined && layer(j + 2)) || (nx != "to" && (nx2 == "each" || nx2 == "every")))) {
      c.per_layer = n;
      return true;
    }
    if ((nx == "per" || nx == "each") && op == "WALL") return c.per_layer = n, true;
    if (nx == "per" && nx2 == "row" && op == "GRID") return c.columns = n, true;
    if (structure_noun(a, j) && !noun) return c.structures = n, true;
    if (layer(j) && !noun) return c.layers = n, true;
    if (nx == "row" && !noun) return c.rows = n, true;
    if (nx == "column" && !noun) return c.columns = n, true;
    if (nx == "high" || nx == "tall" || nx == "deep" || nx == "layer") return c.high = n, true;
    if (nx == "long" || nx == "wide" || nx == "across") return c.per_layer = n, true;
    return false;
  }

  bool read_before(std::size_t i, int n) {
    const std::string& pv = i > 0 ? a.at(i - 1) : a.at(a.size());
    const std::string& pv2 = i > 1 ? a.at(i - 2) : a.at(a.size());
    if (pv == "of" && i >= 2 && layer(i - 2)) return c.per_layer = n, true;
    if (pv == "of" && pv2 == "row") return c.columns = n, true;
    // "a length of four bricks and a height of two", "a height of 3 courses"
    if (pv == "of" && (a.raw(i - 2) == "length" || a.raw(i - 2) == "width")) return c.per_layer = n, true;
    if (pv == "of" && a.raw(i - 2) == "height") return c.high = n, true;
    // "a two-course wall of four": so many in each course, once the courses are known
    if (pv == "of" && i >= 2 && a.at(i - 2) == "wall" && (c.layers || c.high) && !c.per_layer)
      return c.per_layer = n, true;
    if (pv == "of" && pv2 == "column") return c.rows = n, true;
    // "three towers of three": so many in each structure
    if (pv == "of" && i >= 2 && structure_noun(a, i - 2) && c.structures > 1) return c.per_layer = n, true;
    if (pv == "each" || (pv == "per" && !layer(i + 1))) return true;
    // "long 4 bricks, high 2 bricks" (the size word first): unless it ends a pair ("2 high 3 long")
    const bool after_count = i >= 2 && a.w()[i - 2].is_num;
    if (!after_count && (a.raw(i - 1) == "long" || a.raw(i - 1) == "length")) return c.per_layer = n, true;
    if (!after_count && (a.raw(i - 1) == "high" || a.raw(i - 1) == "tall" || a.raw(i - 1) == "height"))
      return c.high = n, true;
    return false;
  }
};

// "a course of four", "one single course", "a first course", "a one-course wall".
void read_course_words(const Analysis& a, const std::string& op, Sizes& c) {
  for (std::size_t k = 1; k < a.size(); ++k) {
    if (!is_layer_word(a, k, op) || a.raw(k).back() == 's') continue;
    std::size_t p = k - 1;
    if (auto ord = ordinal_word(a.raw(p)); ord && *ord > 1) {
      c.course_ordinal = *ord;  // "a third course"
      continue;
    }
    if (a.raw(p) == "first" || a.at(p) == "single" || a.raw(p) == "lone") {
      c.single_course = true;
      continue;
    }
    if ((a.raw(p) == "a" || a.raw(p) == "one") && a.at(k + 1) == "of") c.single_course = true;
    // "an edging course of five", "a soldier course": one course of that kind
    if (a.raw(p) == "edging" || a.raw(p) == "soldier" || a.raw(p) == "header" || a.raw(p) == "coping")
      c.single_course = true;
  }
}

}  // namespace

Sizes read_sizes(const Analysis& a, const std::string& op, const std::vector<Length>& lengths) {
  Sizes c;
  const auto& w = a.w();
  std::vector<bool> used(a.size(), false);
  for (const auto& l : lengths) {
    for (std::size_t k = l.begin; k < l.end; ++k) used[k] = true;
  }
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    if (m.by_name || m.kind == Mention::Kind::kMissing) {
      for (std::size_t k = m.head; k < m.end; ++k) used[k] = true;
    }
  }
  Reader r{a, op, c, used};
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (used[i] || !is_whole(w[i]) || one_as_pronoun(a, i)) continue;
    // "end to end in one line", "in a single row": one row, not one object ("one tower" is read
    // below as one structure)
    if (a.raw(i) == "one" && i + 1 < a.size() &&
        (a.at(i + 1) == "row" || a.at(i + 1) == "line" || a.raw(i + 1) == "column"))
      continue;
    // "300 apart", "400 on centre", "100 between them": a spacing, no count
    if (is_gap_word(a, i + 1) || is_pitch_word(a, i + 1) || (a.at(i + 1) == "on" && is_pitch_word(a, i + 2))) continue;
    const int n = static_cast<int>(w[i].num);
    used[i] = true;
    if (r.read_pair(i, n) || r.read_second_of_pair(i, n) || r.read_after(i, n) || r.read_before(i, n)) continue;
    c.total = c.total ? c.total : n;
  }
  read_course_words(a, op, c);
  if (c.single_course && !c.layers && !c.high) c.layers = 1;
  for (std::size_t k = 0; k < used.size(); ++k) {
    if (used[k]) c.used.push_back(k);
  }
  return c;
}

}  // namespace mortar::interpret::internal
