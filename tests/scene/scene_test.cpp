// Verifies scene/scene.hpp on scenes built here: lookup by exact name, who stands on whom (the
// file's `on` first, else the highest top within 2 mm of an object's bottom under its footprint,
// CONTRACT §3), support chains down to the floor, and the robot model taken from the registry.
#include "mortar/scene/scene.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace mortar::scene {
namespace {

Object box(const std::string& name, const std::string& type, const Vec3& size, const Vec3& centre,
           const std::string& on = "") {
  Object o;
  o.name = name;
  o.type = type;
  o.size = size;
  o.X_WO = make_pose(centre);
  o.on = on;
  return o;
}

// A table on the floor, a pallet on it (found from geometry), a brick on the pallet (found from
// geometry, 1 mm above: within the 2 mm), a brick the file says stands on the table, and a
// brick floating 5 cm above the table (on nothing).
Scene cell() {
  return Scene("cell", RobotSetup{},
               {box("Table_1", "table", Vec3(1.0, 1.0, 0.75), Vec3(1.5, 0, 0.375)),
                box("Pallet_1", "pallet", Vec3(0.6, 0.6, 0.10), Vec3(1.5, 0, 0.80)),
                box("brick_1", "brick", Vec3(0.2, 0.1, 0.06), Vec3(1.5, 0, 0.881)),
                box("brick_2", "brick", Vec3(0.2, 0.1, 0.06), Vec3(1.9, 0.4, 0.90), "Table_1"),
                box("brick_3", "brick", Vec3(0.2, 0.1, 0.06), Vec3(1.9, -0.4, 0.83))});
}

TEST(Scene, FindsObjectsByExactName) {
  const Scene s = cell();
  EXPECT_EQ(s.name(), "cell");
  EXPECT_EQ(s.objects().size(), 5u);
  ASSERT_NE(s.find("Pallet_1"), nullptr);
  EXPECT_EQ(s.find("Pallet_1")->type, "pallet");
  EXPECT_EQ(s.index_of("brick_2"), 3);
  EXPECT_EQ(s.find("pallet_1"), nullptr);  // names are exact
  EXPECT_EQ(s.index_of("Table_9"), -1);
}

TEST(Scene, SupportsFromTheFileThenFromGeometry) {
  const Scene s = cell();
  EXPECT_EQ(s.support_of("Table_1"), "");
  EXPECT_EQ(s.support_of("Pallet_1"), "Table_1");
  EXPECT_EQ(s.support_of("brick_1"), "Pallet_1");  // the highest top under it, not the table
  EXPECT_EQ(s.support_of("brick_2"), "Table_1");   // the file says so, though it floats
  EXPECT_EQ(s.support_of("brick_3"), "");          // 5 cm above the table: more than 2 mm
  EXPECT_EQ(s.support_of("no_such_object"), "");
}

TEST(Scene, ChainsAndWhatStandsOnWhat) {
  const Scene s = cell();
  EXPECT_EQ(s.support_chain("brick_1"), (std::vector<std::string>{"Pallet_1", "Table_1"}));
  EXPECT_TRUE(s.rests_on("brick_1", "Table_1"));
  EXPECT_TRUE(s.rests_on("brick_1", "Pallet_1"));
  EXPECT_FALSE(s.rests_on("Table_1", "brick_1"));
  EXPECT_EQ(s.supported_by("Table_1"), (std::vector<std::string>{"Pallet_1", "brick_2"}));
  EXPECT_EQ(s.supported_by("brick_3"), std::vector<std::string>{});
}

TEST(Scene, ASupportLoopEnds) {
  // A file can say A stands on B and B on A; the chain stops instead of running forever.
  const Scene s("loop", RobotSetup{},
                {box("A", "block", Vec3(0.1, 0.1, 0.1), Vec3(1, 0, 0.05), "B"),
                 box("B", "block", Vec3(0.1, 0.1, 0.1), Vec3(1, 0, 0.15), "A")});
  EXPECT_LE(s.support_chain("A").size(), 3u);
  EXPECT_TRUE(s.rests_on("A", "B"));
}

TEST(Scene, TheRobotModelComesFromTheRegistry) {
  RobotSetup abb;
  abb.model = "abb_irb4600_60_205";
  const Scene s("abb", abb, {});
  EXPECT_EQ(s.robot_model().name(), "abb_irb4600_60_205");
  EXPECT_EQ(Scene().robot_model().name(), "kuka_kr60_3");  // the default set-up
  RobotSetup unknown;
  unknown.model = "abb_irb120";
  EXPECT_THROW(Scene("bad", unknown, {}), std::invalid_argument);
}

}  // namespace
}  // namespace mortar::scene
