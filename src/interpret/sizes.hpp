#pragma once
// Sizes said in words: every free whole number classified by the words around it. "3 by 4",
// "4x3" (a pair), "5 high", "6 long", "two courses", "three bricks to a course", "a single
// course of four", "2 rows of 3", "one tower" (a structure, not one object). A number next to
// such a word is a count, never a length that lacks its unit.
#include <string>
#include <vector>

#include "analysis.hpp"

namespace mortar::interpret::internal {

struct Sizes {
  int layers = 0, per_layer = 0, total = 0, rows = 0, columns = 0, high = 0;
  int cross_a = 0, cross_b = 0;  // "N by M", "N x M"
  int structures = 0;            // "one tower", "three towers": how many structures
  int course_ordinal = 0;        // "a third course": the course number named
  bool single_course = false;    // "a course of four", "one course", "a single course"
  std::vector<std::size_t> used; // the words read as sizes
};

bool is_whole(const Word& w);
// True for words that name a course of a wall ("course", "layer", "tier"; "row" for a wall).
bool is_layer_word(const Analysis& a, std::size_t k, const std::string& op);

Sizes read_sizes(const Analysis& a, const std::string& op, const std::vector<Length>& lengths);

}  // namespace mortar::interpret::internal
