#pragma once
// The lexicon: surface words -> canonical words (synonyms, plurals, spelling variants), with
// typo tolerance (edit distance <= 1 for words of 4+ letters, <= 2 for 7+) against the
// lexicon and the scene's own words (names, types, colours, materials, labels).
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "mortar/scene/scene.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

struct Sentence {
  std::vector<Word> words;
  int corrections = 0;  // how many words were typo-corrected
};

// Canonical form of a single known word, or "" when the word is not in the lexicon.
std::string canonical(std::string_view word);

// True when the word (or its singular) is in the lexicon or the list of known words.
bool is_known_word(std::string_view word);

// The known word (lexicon or scene) a typed word is a slip of, if one is clearly likeliest.
std::optional<std::string> typo_fix(std::string_view typed, const std::set<std::string, std::less<>>& scene_words);

// The basic colours a colour word lies between ("magenta": purple, pink), or none.
std::vector<std::string> alike_colours(std::string_view word);
// True when a colour word of alike_colours is a shade of its first colour ("charcoal": a dark
// grey): that one is meant when the scene has it and others of the list too.
bool shade_of_first(std::string_view word);

// Tokenises, canonicalises, corrects typos and merges numbers.
Sentence analyse(std::string_view text, const scene::Scene& scene);

// True for a kind of fixed surface that work is built on (a table, a bench, a stand for a
// tower), as opposed to a supply that only holds objects to take (a pallet, a cart, a shelf).
bool is_work_surface_kind(std::string_view type);

// True when `w` is a determiner or filler that may stand inside a noun phrase.
bool is_determiner(std::string_view w);
// True for canonical direction words (left, right, forward, backward, up, down, compass).
bool is_direction(std::string_view w);
bool is_compass(std::string_view w);

}  // namespace mortar::interpret::internal
