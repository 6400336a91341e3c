// Verifies rearranging on the only surface through every layer of a turn (layout, motions,
// the timed, collision-checked trajectory with the gripper's jaws): towers keep their bottom
// object where it stands and take the objects in an order the jaws have room for; rows and
// grids go into free space or onto spots earlier picks vacate.
#include <gtest/gtest.h>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"
#include "../support/scenes.hpp"

namespace mortar::session {
namespace {

using nlohmann::json;

scene::Scene load(const std::string& name) { return mortar::testing::load_data("scenes_genp/" + name); }

bool moved(const Session& s, const std::string& name) { return s.plan().layout.index_of(name) >= 0; }

TEST(InPlace, ATowerOnANamedBottomTakesTheNearCubesFirst) {
  // green_cube has orange_cube 8 mm beside it: orange must go before the tower rises.
  Session s(load("play_table_blocks.json"));
  const Turn& t = s.apply(json::parse(R"([{"op": "STACK", "target": "Play_Table", "source": "Play_Table",
                                            "object_type": "cube", "bottom": "green_cube", "count": 5}])"),
                          "put the cubes in a tower with the green cube at the bottom", "builtin");
  ASSERT_EQ(t.status, Status::kOk) << t.message;
  EXPECT_FALSE(moved(s, "green_cube"));
  EXPECT_EQ(s.plan().layout.placements.size(), 4u);
  EXPECT_EQ(s.plan().layout.placements.front().object, "orange_cube");
}

TEST(InPlace, AnOrderedTowerKeepsItsBottomWhereItStands) {
  Session s(load("play_table_blocks.json"));
  const Turn& t = s.apply(json::parse(R"([{"op": "STACK", "target": "Play_Table",
                                            "objects": ["yellow_cube", "red_block_2", "red_block_1"]}])"),
                          "red_block_1 on red_block_2 on yellow_cube", "builtin");
  ASSERT_EQ(t.status, Status::kOk) << t.message;
  EXPECT_FALSE(moved(s, "yellow_cube"));
  ASSERT_EQ(s.plan().layout.placements.size(), 2u);
  EXPECT_EQ(s.plan().layout.placements[0].object, "red_block_2");
  EXPECT_EQ(s.plan().layout.placements[1].object, "red_block_1");
}

TEST(InPlace, RowsAndGridsOfTheObjectsOnTheirOwnTable) {
  for (const char* program :
       {R"([{"op": "LINEAR", "source": "Deck_Table", "target": "Deck_Table", "count": 4, "orientation": "perpendicular"}])",
        R"([{"op": "LINEAR", "source": "Deck_Table", "target": "Deck_Table", "count": 6}])",
        R"([{"op": "LINEAR", "source": "Deck_Table", "target": "Deck_Table", "count": 3, "start": "back_edge"}])",
        R"([{"op": "GRID", "source": "Deck_Table", "target": "Deck_Table", "rows": 2, "columns": 3}])",
        R"([{"op": "GRID", "source": "Deck_Table", "target": "Deck_Table", "rows": 3, "columns": 2, "gap_m": 0.05}])",
        R"([{"op": "STACK", "source": "Deck_Table", "target": "Deck_Table", "count": 3}])"}) {
    SCOPED_TRACE(program);
    Session s(load("deck_pavers.json"));
    const Turn& t = s.apply(json::parse(program), "in place", "builtin");
    EXPECT_EQ(t.status, Status::kOk) << t.message;
  }
}

}  // namespace
}  // namespace mortar::session
