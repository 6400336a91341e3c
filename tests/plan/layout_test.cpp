// Verifies plan/layout.hpp: a layout finds each placement by its object's exact name, in
// execution order, and says −1 for an object it does not move.
#include "mortar/plan/layout.hpp"

#include <gtest/gtest.h>

namespace mortar::plan {
namespace {

TEST(Layout, IndexOfFindsPlacementsByObjectName) {
  Layout l;
  EXPECT_EQ(l.index_of("brick_1"), -1);  // an empty plan moves nothing
  for (const char* name : {"brick_3", "brick_1", "brick_2"}) {
    Placement p;
    p.object = name;
    p.task = 0;
    l.placements.push_back(p);
  }
  l.tasks.push_back({"WALL", "Table_1", "Table_2", "a 1-layer wall of 3 bricks on Table_2"});
  EXPECT_EQ(l.index_of("brick_3"), 0);  // execution order, not name order
  EXPECT_EQ(l.index_of("brick_2"), 2);
  EXPECT_EQ(l.index_of("Brick_2"), -1);
  EXPECT_EQ(l.index_of("brick_"), -1);
  EXPECT_EQ(l.tasks[static_cast<std::size_t>(l.placements[0].task)].target, "Table_2");
}

}  // namespace
}  // namespace mortar::plan
