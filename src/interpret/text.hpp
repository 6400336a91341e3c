#pragma once
// Text normalisation for the built-in interpreter: raw utterance -> lower-case tokens.
// Splits "10cm" -> "10" "cm", "3x3" -> "3" "x" "3", keeps object names such as "brick_3",
// turns 5" / 5' after a number into inch / foot, and maps a few non-ASCII signs (°, ×).
#include <string>
#include <string_view>
#include <vector>

namespace mortar::interpret::internal {

// One word of the utterance after analysis (see lexicon.hpp for the canonical form).
struct Word {
  std::string raw;         // lower-case token as typed ("bircks", "10", ",")
  std::string w;           // canonical word ("brick"); numbers keep their text
  bool is_num = false;     // a number (digits or number words, merged)
  double num = 0.0;        // its value
  bool corrected = false;  // w came from a typo correction
  bool possessive = false; // the token was followed by 's ("robot's")
};

// Lower-case tokens; punctuation , . ? ! ; : ( ) [ ] = # are separate tokens.
std::vector<std::string> split_tokens(std::string_view text);

// Optimal-string-alignment edit distance (a swap of two neighbours counts 1).
int edit_distance(std::string_view a, std::string_view b);

// True for a token made only of digits and at most one '.', e.g. "10", "1.5".
bool is_decimal(std::string_view s);

bool is_punct(std::string_view s);

// "1. lay a row … 2. stack …", "step one: … step two: …", "1) … 2) …": the numbers that count
// the steps of one turn become full stops (each step a clause of its own). The tokens joined
// by spaces, or the text unchanged when it numbers no steps.
std::string without_step_numbers(std::string_view text);

}  // namespace mortar::interpret::internal
