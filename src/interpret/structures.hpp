#pragma once
// Structures that already stand in the scene (not planned): a wall (courses of objects side by
// side), a tower (objects each on the one below), a row (one course). Read from the scene's
// supports and heights, so "the wall" and "the tower" can be built on.
#include <string>
#include <vector>

#include "references.hpp"

namespace mortar::interpret::internal {

struct StandingStructure {
  enum class Kind { kWall, kTower, kRow };
  Kind kind = Kind::kWall;
  std::string support;               // the table it stands on
  std::string type;                  // what it is made of
  std::vector<std::string> objects;  // bottom course first
  int layers = 0, per_layer = 0;
  int top_short = 0;                 // a wall's top course has this many fewer than its widest
};

// `gapped_rows`: a single course laid with gaps up to half an object's length (pavers on 250 mm
// centres) is a row too; read so only where a row is to be built on ("add one at each end").
std::vector<StandingStructure> standing_structures(const SceneIndex& index, bool gapped_rows = false);

// The noun a person uses for it: "wall", "tower", "row".
std::string structure_noun(StandingStructure::Kind k);

}  // namespace mortar::interpret::internal
