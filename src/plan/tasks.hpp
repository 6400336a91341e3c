#pragma once
// Task primitives → placements: the paper's eq. 2–3, laid out in the target's own frame.
#include <string>
#include <vector>

#include "arrange.hpp"
#include "mortar/plan/planner.hpp"

namespace mortar::plan::internal {

Expected<Applied> expand(const Layout& layout, const primitives::Wall& w, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Grid& g, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Linear& l, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Stack& s, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Place& p, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Continue& c, const scene::Scene& scene);
Expected<Applied> expand(const Layout& layout, const primitives::Arc& a, const scene::Scene& scene);      // arc.cpp
Expected<Applied> expand(const Layout& layout, const primitives::Stepped& s, const scene::Scene& scene);  // stepped.cpp

// A wall in a mason's bond (running with half bricks, English, Flemish), round a corner or
// with an opening under a lintel (masonry.cpp).
Expected<Applied> expand_bonded(const Layout& layout, const primitives::Wall& w, const scene::Scene& scene);

// One way to lay the task: its pattern and, when it is not the way asked, what was changed.
struct Option {
  Pattern pattern;
  std::string note;  // ", turned to run front to back so it fits on Table_A"
};

// Lays the first option that fits on the target, where the user said, else where it is clear
// of what stands there. `too_big` is the refusal when none fits; `kinds` as commit_pattern's.
Expected<Applied> lay(const Layout& layout, const scene::Scene& scene, const primitives::Task& t,
                      const std::vector<const scene::Object*>& objs, const std::vector<Option>& options,
                      TaskInfo info, const std::string& too_big, const std::vector<int>& kinds = {});

// Courses from a stated height, objects per course from a stated length (objects of `size`);
// what is stated is honoured or refused. `note` gains what was worked out.
Expected<primitives::Wall> wall_counts(primitives::Wall w, const Vec3& size, std::string& note);

// plan/from_model.cpp: the scene's target structure, built from the supply.
Expected<Applied> expand(const Layout& layout, const primitives::BuildModel& b, const scene::Scene& scene);

}  // namespace mortar::plan::internal
