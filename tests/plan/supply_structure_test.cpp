// Verifies where objects come from when no source is said (CONTRACT §2 "Where objects come from
// and go"): stock on pallets and bins is taken before a tower or wall that stands on a table,
// and such a structure is only taken apart, from its top, when the stock runs short.
#include <gtest/gtest.h>

#include "v2_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply_reachable;
using testing::load9;

TEST(SupplyStructure, StockInTheBinGoesBeforeTheTowerOnThePlinth) {
  // s2: four grey blocks in Block_Bin, a tower of two (block_1 under block_2) on the Plinth
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "STACK", "target": "Wall_Table", "object_type": "block", "count": 5,
                                    "anchor": "left_side"}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 5u);
  EXPECT_EQ(l->index_of("block_1"), -1) << "the tower's bottom block was taken while stock was left";
  for (const char* n : {"block_3", "block_4", "block_5", "block_6", "block_2"})
    EXPECT_NE(l->index_of(n), -1) << n << " should be used";
}

TEST(SupplyStructure, TheWallOnAnotherTableIsNoSupplyWhileStockLasts) {
  // twelve bricks on the pallet, a wall of eight on Wall_Table: a row of six on the Plinth
  const auto s = load9("s2_partial_wall_tower.json");
  auto l = apply_reachable({}, R"([{"op": "WALL", "target": "Plinth", "object_type": "brick", "layers": 3,
                                    "per_layer": 2}])", s);
  ASSERT_TRUE(l) << l.error().message();
  for (int k = 21; k <= 28; ++k) {
    const std::string n = "brick_" + std::to_string(k);
    EXPECT_EQ(l->index_of(n), -1) << n << " of the standing wall was taken";
  }
}

}  // namespace
}  // namespace mortar::plan
