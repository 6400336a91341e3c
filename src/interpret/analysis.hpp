#pragma once
// One analysed utterance with everything the task and refinement parsers share: the words,
// the object mentions, the scene index, the conversation, and (when the utterance answers a
// clarification question) the answer to fill into the earlier request.
#include <optional>
#include <string>
#include <vector>

#include "draft.hpp"
#include "lexicon.hpp"
#include "numbers.hpp"
#include "references.hpp"

namespace mortar::interpret::internal {

// What a short reply to a clarification question supplies.
struct Answer {
  bool active = false;
  std::vector<std::string> names;  // objects named (or picked by ordinal from the choices)
  int layers = 0, per_layer = 0;   // "3 layers of 3"
  int rows = 0, columns = 0;       // "3 by 4"
  int count = 0;                   // a lone number
  std::string unit;                // "cm", "mm", …
  std::string direction;           // "left"
  std::string type;                // "bricks"
};

struct Analysis {
  Sentence s;
  std::vector<Mention> mentions;
  const SceneIndex* index = nullptr;
  const Context* ctx = nullptr;
  Answer answer;
  std::vector<bool> in_mention;  // per word: part of an object mention

  const std::vector<Word>& w() const { return s.words; }
  std::size_t size() const { return s.words.size(); }
  const std::string& at(std::size_t i) const;  // canonical word or "" past the end
  const std::string& raw(std::size_t i) const;
  bool has(std::string_view canon) const;
  bool has_raw(std::string_view word) const;
  // Index of the first canonical word `canon` at or after `from`, or size().
  std::size_t find(std::string_view canon, std::size_t from = 0) const;
  // True when the canonical words `seq` (space separated) occur in order, contiguously.
  bool has_seq(std::string_view seq) const;
  std::size_t find_seq(std::string_view seq, std::size_t from = 0) const;
};

Analysis make_analysis(std::string_view text, const SceneIndex& index, const Context& ctx);

// Helpers to build results.
Interpretation program(nlohmann::json prog, double confidence);
Interpretation clarify(std::string question, std::vector<std::string> choices, double confidence = 0.4);
// Words that are not a task (rejected).
Interpretation reject(std::string reason);
// A real task that cannot be carried out here, said before planning: it does not fit, there
// are too few objects, it is out of reach (infeasible, CONTRACT §4).
Interpretation refuse(std::string reason);

// "Table_1 or Table_2", "Table_1, Table_2 or Table_3".
std::string or_list(const std::vector<std::string>& names);
// The vague amount a phrase names (tiny, slightly, a_bit, somewhat, a_lot) and its span.
struct AmountHit {
  std::string amount;
  std::size_t begin = 0, end = 0;
};
std::optional<AmountHit> find_amount(const Analysis& a);

// Lengths measured in objects of the scene: "one block-width", "two brick lengths", "a cube
// width" (the object's shorter / longer horizontal side, or its height for "height").
std::vector<Length> object_lengths(const Analysis& a);

// The anchor (center, left_edge, …, back_left_corner, left_side, …) a phrase names.
struct AnchorHit {
  std::string anchor;
  std::size_t begin = 0, end = 0;  // the words of the phrase
  bool start = false;              // introduced by "starting from", "begin at"
};
std::optional<AnchorHit> find_anchor(const Analysis& a);

// Plan-level helpers from the conversation.
// The most recent turn with a program (status ok), or nullptr.
const PastTurn* last_program_turn(const Context& ctx);
// The target of the task a selection refers to (default frame of a change), or "".
std::string default_support(const Context& ctx, const nlohmann::json& selection);

}  // namespace mortar::interpret::internal
