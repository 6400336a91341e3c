#pragma once
// Which objects a task takes: the ones it names, then enough of the right kind (and colour,
// material) from its source or from whichever supply holds them, not already placed, not
// excluded, in an order the robot can pick them (from a pile the top first).
#include <string>
#include <unordered_set>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/primitives/primitives.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::plan::internal {

// The kind of object a task means when none is named: the most common kind resting on
// `source` that is not yet placed.
std::string default_type(const Layout& layout, const scene::Scene& scene, const std::string& source);

// `count` objects of `type` from `source`, top first; `what` names the task for the message
// ("a 3 × 3 wall"). Fails with how many there are.
Expected<std::vector<const scene::Object*>> take_supply(const Layout& layout,
                                                        const scene::Scene& scene,
                                                        const std::string& source,
                                                        const std::string& type, int count,
                                                        const std::string& what);

struct Chosen {
  std::vector<const scene::Object*> objects;  // in pick order (named ones in their order)
  std::string source;                         // the one supply they come from ("" if several)
};

// `count` objects for task `t`: its named `objects` first, then from its source (or any
// supply when it names none) those of its type and filter, not excluded, top of a pile first.
// `keep_placed`: named objects the plan already moves may be used again (their earlier
// placements are the caller's to drop). Fails with what there is and what was asked.
Expected<Chosen> choose_objects(const Layout& layout, const scene::Scene& scene,
                                const primitives::Task& t, int count, const std::string& what);

// The movable objects a task may take (any kind): not placed by the plan, not excluded nor in
// `used`, of its source (else any supply but its target), matching its filter, with nothing
// the plan puts on them.
std::vector<const scene::Object*> supply_pool(const Layout& layout, const scene::Scene& scene,
                                             const primitives::Task& t, std::unordered_set<std::string> used = {});

// The supply an object is taken from: what the bottom of its pile stands on.
std::string supply_of_object(const scene::Scene& scene, const std::string& name);

// Plural of a type word for messages: brick → bricks, box → boxes.
std::string plural(const std::string& word, int n);

// True when the words name the same kind (case and a plural s aside).
bool same_type(const std::string& a, const std::string& b);

}  // namespace mortar::plan::internal
