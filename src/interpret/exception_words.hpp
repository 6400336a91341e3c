#pragma once
// The words the exception, fraction and rest readers share: tokens with their place in the text,
// number and fraction words, the scene type a noun means, the scene colour a word means, and the
// left-out phrase ("except the red ones", "but two", "other than brick_5").
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "references.hpp"
#include "size_words.hpp"

namespace mortar::interpret::internal::exception_words {

struct Token {
  std::string w;  // lower case, letters and digits only
  std::size_t begin, end;
  bool comma_after;
};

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
  std::optional<SizeWord> size_left;      // "apart from the big ones": those of that size stay
  std::size_t place_begin = 0, place_end = 0;  // "every block in the front half of the bench except …"
};

std::vector<Token> tokens(std::string_view text);
// "2/3 of the bricks" as "2 thirds of the bricks", "50% of" as "50 percent of" (denominators 2
// to 5), so that the fraction reader sees words.
std::string fractions_in_words(std::string_view text);
// "three", "12": the count, or -1.
int number(const std::string& w);
// "half": 2, "thirds": 3 …, "percent": 100, or 0.
int parts(const std::string& w);
// The scene type a noun means, singular or plural ("cubes", "boxes", "blocks"), or "".
std::string type_of_noun(const SceneIndex& idx, const std::string& w);
// The colour some object of the scene has that the word says ("charcoal": black), or "".
std::string scene_colour(const SceneIndex& idx, const std::string& w);
bool is_colour(const SceneIndex& idx, const std::string& w);
bool at(const std::vector<Token>& t, std::size_t i, std::string_view w);
// "(all the) red (bricks)", "(every) red and blue (block)": colours before the noun at k, which
// keep only those; k ends on the noun when there is one after them.
void read_kept_colours(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k, Phrase& p);
// "except (for)", "but", "bar", "save", "apart from", "other than" at k; k past it.
bool exception_word(const std::vector<Token>& t, std::size_t& k);
// "the red one", "the black and the white ones", "two", "one of them": what is left out.
bool read_left_out(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k, const std::string& noun, Phrase& p);

}  // namespace mortar::interpret::internal::exception_words
