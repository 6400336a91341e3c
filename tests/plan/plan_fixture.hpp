#pragma once
// Shared set-up for planner tests: the shipped scenes and a helper that applies programs.
#include <gtest/gtest.h>

#include "mortar/plan/motion.hpp"
#include "mortar/plan/planner.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::plan::testing {

inline scene::Scene load(const std::string& name) { return mortar::testing::load_example(name); }

// Applies a JSON program to a layout; failures come back as the error.
inline Expected<Layout> apply(const Layout& start, const std::string& program, const scene::Scene& s) {
  Diagnostics d;
  auto prog = primitives::parse_program(nlohmann::json::parse(program), s, d);
  if (!prog) return Error(ErrorCode::kBadInput, d.joined());
  Layout l = start;
  for (const auto& p : prog->items) {
    auto a = apply_primitive(l, p, s);
    if (!a) return a.error();
    l = a->layout;
  }
  if (auto ok = check_layout(l, s); !ok) return ok.error();
  return l;
}

inline const char* kPaperWall =
    R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick", "layers": 3, "per_layer": 3}])";
inline const char* kPaperBeams =
    R"([{"op": "LINEAR", "source": "Stack_1", "target": "Assembly_Table", "object_type": "beam", "count": 5,
         "spacing": "even", "orientation": "parallel", "start": "left_edge"}])";

}  // namespace mortar::plan::testing
