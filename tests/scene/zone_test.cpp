// Verifies scene/zone.hpp: the scene file's words for each kind (docs/SCENE.md), and which world
// points lie inside a zone's box, faces included, for a box turned about z and one not.
#include "mortar/scene/zone.hpp"

#include <gtest/gtest.h>

#include "mortar/scene/scene.hpp"

namespace mortar::scene {
namespace {

TEST(Zone, KindWords) {
  EXPECT_EQ(zone_kind_word(ZoneKind::kKeepOut), "keep_out");
  EXPECT_EQ(zone_kind_word(ZoneKind::kReducedSpeed), "reduced_speed");
  Zone z;
  EXPECT_TRUE(z.keep_out());
  z.kind = ZoneKind::kReducedSpeed;
  EXPECT_FALSE(z.keep_out());
}

TEST(Zone, ContainsPointsInsideAndOnItsFaces) {
  Zone z;
  z.size = Vec3(2.0, 1.0, 0.5);
  z.X_WZ = make_pose(Vec3(3, 0, 0.25));
  EXPECT_TRUE(z.contains(Vec3(3, 0, 0.25)));
  EXPECT_TRUE(z.contains(Vec3(4.0, 0.5, 0.5)));     // a corner: faces count
  EXPECT_FALSE(z.contains(Vec3(4.001, 0, 0.25)));   // 1 mm past the +x face
  EXPECT_FALSE(z.contains(Vec3(3, 0, 0.501)));
  // Turned 90° about z, the 2 m side runs along world y.
  z.X_WZ = make_pose(Vec3(3, 0, 0.25), Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()).toRotationMatrix());
  EXPECT_TRUE(z.contains(Vec3(3, 0.99, 0.25)));
  EXPECT_FALSE(z.contains(Vec3(3.9, 0, 0.25)));
  EXPECT_TRUE(z.box().size == z.size);
}

TEST(Zone, TheSceneFindsItsZonesByName) {
  Zone a;
  a.name = "walkway";
  a.kind = ZoneKind::kReducedSpeed;
  a.max_tcp_speed = 0.25;
  const Scene s("zones", RobotSetup{}, {}, {a});
  ASSERT_NE(s.find_zone("walkway"), nullptr);
  EXPECT_DOUBLE_EQ(s.find_zone("walkway")->max_tcp_speed, 0.25);
  EXPECT_EQ(s.find_zone("Walkway"), nullptr);
}

}  // namespace
}  // namespace mortar::scene
