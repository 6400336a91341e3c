#pragma once
// Object references: which scene objects a phrase means. By exact name ("Table_2"), by name
// words ("table 2", "table two", "table #2", "assembly table"), by label ("the supply table"),
// by ordinal ("the second table"), by type and its synonyms ("the timber", "studs"), by colour
// or material ("the red bricks"), and pronouns ("it", "them", "everything").
#include <string>
#include <vector>

#include "lexicon.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::interpret::internal {

// What the interpreter knows about the scene's words.
class SceneIndex {
 public:
  explicit SceneIndex(const scene::Scene& scene);
  const scene::Scene& scene() const { return *scene_; }

  // The scene type a noun means ("timber" -> "beam"), or "".
  std::string type_of_word(std::string_view w) const;
  bool is_type(std::string_view t) const;
  // Types of objects that stand on something (what can be picked).
  const std::vector<std::string>& movable_types() const { return movable_; }
  bool is_movable_type(std::string_view t) const;
  // Names of objects of a type, in scene order.
  std::vector<std::string> of_type(std::string_view t) const;
  // Where objects of a type lie: the first support of another type down each object's chain.
  std::vector<std::string> sources_of(std::string_view t) const;
  // Names of the objects of `type` that lie on `support` (directly or through others).
  std::vector<std::string> on_support(std::string_view type, std::string_view support) const;
  // Supports: objects that are not movable (tables, racks, pallets), in scene order.
  const std::vector<std::string>& supports() const { return supports_; }
  std::string type_of(std::string_view name) const;
  // Display form: "Table 5" from "table" and 5.
  static std::string display(std::string_view type, long n);

 private:
  const scene::Scene* scene_;
  std::vector<std::string> movable_;
  std::vector<std::string> supports_;
};

struct Mention {
  enum class Kind { kObject, kType, kPronoun, kMissing };
  Kind kind = Kind::kObject;
  std::size_t begin = 0, end = 0;  // words [begin, end), modifiers included
  std::size_t head = 0;            // the noun
  std::vector<std::string> names;  // the objects meant (all candidates for kType)
  std::string type;                // the type word (for kType / kMissing)
  std::string missing;             // "Table 5" for kMissing
  int count = 0;                   // a number right before the noun ("5 beams"); 1 for "a"
  bool plural = false;
  bool definite = false;           // "the …"
  bool by_name = false;            // named by its name or number
  std::size_t name_begin = static_cast<std::size_t>(-1);  // a name's first word ("left" of "left pallet")
  std::vector<std::string> choices;  // for kMissing: the objects a colour word lies between
};

std::vector<Mention> find_mentions(const Sentence& s, const SceneIndex& index);

// True when word `i` lies inside one of the mentions (modifiers included).
bool covered_by_mention(const std::vector<Mention>& ms, std::size_t i);

}  // namespace mortar::interpret::internal
