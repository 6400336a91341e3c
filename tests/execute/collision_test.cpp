// Verifies the FCL collision model against hand-placed boxes: which robot part is named, allowed
// contacts, the carried object, touching objects not counting as contact; and an object that
// names a mesh (a ring the test writes as an OBJ file) collides by its triangles, not its box.
#include <gtest/gtest.h>
#include <unistd.h>

#include "mortar/scene/mesh.hpp"
#include "../support/meshes.hpp"

#include "mortar/execute/collision.hpp"
#include "mortar/robot/registry.hpp"
#include "mortar/execute/trajectory.hpp"

namespace mortar::execute {
namespace {

scene::Object cube(const std::string& name, const Vec3& centre, double size) {
  scene::Object o;
  o.name = name;
  o.type = "block";
  o.size = Vec3::Constant(size);
  o.X_WO = make_pose(centre);
  return o;
}

scene::Scene with(std::vector<scene::Object> objects) {
  scene::RobotSetup r;
  r.X_FT = make_pose(Vec3(0, 0, 0.2));
  return scene::Scene("test", r, std::move(objects));
}

TEST(CollisionWorld, HomeIsFreeInAnEmptyCell) {
  const auto s = with({cube("far", Vec3(3, 3, 0.5), 0.5)});
  const auto g = make_geometry(s);
  CollisionWorld w(s, g);
  EXPECT_FALSE(w.check(robot::robot_model("kuka_kr60_3").home()));
  EXPECT_EQ(w.checks(), 1u);
}

TEST(CollisionWorld, NamesThePartThatHits) {
  const auto base = with({});
  const auto g = make_geometry(base);
  const Vec3 p_forearm = (g.frames(robot::robot_model("kuka_kr60_3").home())[3] * Vec3(0.4, 0, 0.145));
  const auto s = with({cube("brick_4", p_forearm, 0.05)});
  CollisionWorld w(s, g);
  auto c = w.check(robot::robot_model("kuka_kr60_3").home());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->part, "the forearm");
  EXPECT_EQ(c->obstacle, "brick_4");
  EXPECT_FALSE(c->carried);
  // Moved away, it is free again.
  w.move_object(0, make_pose(Vec3(3, 0, 0.5)));
  EXPECT_FALSE(w.check(robot::robot_model("kuka_kr60_3").home()));
}

TEST(CollisionWorld, GripperContactIsAllowedOnlyWhenSaid) {
  const auto base = with({});
  const auto g = make_geometry(base);
  const Pose X_WF = g.frames(robot::robot_model("kuka_kr60_3").home())[robot::kFlangeFrame];
  const Vec3 p_jaw = X_WF * Vec3(0.065, 0, 0.15);
  const auto s = with({cube("brick_1", p_jaw, 0.03)});
  CollisionWorld w(s, g);
  auto c = w.check(robot::robot_model("kuka_kr60_3").home());
  ASSERT_TRUE(c);
  EXPECT_EQ(c->part, "the gripper's jaw");
  Allowed allowed;
  allowed.gripper = {0};
  EXPECT_FALSE(w.check(robot::robot_model("kuka_kr60_3").home(), allowed));
}

TEST(CollisionWorld, CarriedObjectHitsAndTouchingDoesNot) {
  const auto base = with({});
  const auto g = make_geometry(base);
  const Pose X_WT = g.frames(robot::robot_model("kuka_kr60_3").home())[robot::kFlangeFrame] * make_pose(Vec3(0, 0, 0.2));
  // A brick hanging under the TCP, a post 0.10 m below its centre, and a block that touches it.
  scene::Object brick = cube("brick_7", Vec3(0, 0, 0), 0.1);
  brick.size = Vec3(0.215, 0.1025, 0.065);
  const Pose X_TO = make_pose(Vec3(0, 0, 0.0325));
  brick.X_WO = X_WT * X_TO;
  const Vec3 below = X_WT * Vec3(0, 0, 0.0325 + 0.0325 + 0.05);  // cube of 0.1 touching the bottom face
  const auto s = with({brick, cube("post", X_WT * Vec3(0.1, 0, 0.06), 0.04), cube("touch", below, 0.1)});
  CollisionWorld w(s, g);
  EXPECT_FALSE(w.check(robot::robot_model("kuka_kr60_3").home())) << "the pads stop kPadGap above the brick";
  w.attach(0, X_TO);
  EXPECT_EQ(w.carried(), 0);
  auto c = w.check(robot::robot_model("kuka_kr60_3").home());
  ASSERT_TRUE(c);
  EXPECT_TRUE(c->carried);
  EXPECT_EQ(c->part, "brick_7");
  EXPECT_EQ(c->obstacle, "post");
  Allowed allowed;
  allowed.carried = {1};
  EXPECT_FALSE(w.check(robot::robot_model("kuka_kr60_3").home(), allowed)) << "touching 'touch' must not count";
  w.detach(make_pose(Vec3(3, 3, 1)));
  EXPECT_EQ(w.carried(), -1);
}

TEST(CollisionWorld, SentencesNameBothPartsAndOfferOnlyRealRemedies) {
  Contact c;
  c.part = "brick_1";
  c.carried = true;
  c.what = "the brick in the gripper";
  c.kind = Contact::Obstacle::kRobot;
  c.obstacle = "the arm's forearm";
  EXPECT_EQ(contact_words(c), "the brick in the gripper would hit the arm's forearm");
  EXPECT_NE(contact_advice(c).find("fold onto itself"), std::string::npos);
  c.kind = Contact::Obstacle::kZone;
  c.obstacle = "the keep-out zone cabinet";
  EXPECT_EQ(contact_words(c), "the brick in the gripper would enter the keep-out zone cabinet");
  EXPECT_EQ(contact_advice(c).find("Move the keep-out"), std::string::npos);
  c.kind = Contact::Obstacle::kObject;
  c.obstacle = "brick_4";
  EXPECT_EQ(contact_advice(c), " Move brick_4 out of the way, or change the arrangement.");
}

// A square ring 0.9 m across with a 0.5 m hole, 0.06 m thick, read back from an OBJ file the test
// writes: the object that names it, centred at `centre`.
scene::Object ring_at(const Vec3& centre, bool with_mesh) {
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("mortar_ring_" + std::to_string(::getpid()) + ".obj");
  mortar::testing::write_obj(file, mortar::testing::triangles_of(mortar::testing::square_ring(0.9, 0.5, 0.06)));
  auto mesh = scene::read_mesh(file.string());
  fs::remove(file);
  EXPECT_TRUE(mesh) << mesh.error().message();
  scene::Object o;
  o.name = "ring";
  o.type = "fixture";
  o.size = Vec3(0.9, 0.9, 0.06);
  o.X_WO = make_pose(centre);
  if (with_mesh && mesh) o.mesh = std::make_shared<const scene::Mesh>(std::move(*mesh));
  return o;
}

TEST(CollisionWorld, AMeshCollidesByItsTrianglesNotItsBox) {
  const auto& home = robot::robot_model("kuka_kr60_3").home();
  const auto g = make_geometry(with({}));
  // The gripper at home points down; its body (0.18 × 0.14 m) sits in the ring's hole.
  const Vec3 p_body = g.frames(home)[robot::kFlangeFrame] * Vec3(0, 0, 0.045);
  const auto boxed = with({ring_at(p_body, false)});
  const auto meshed = with({ring_at(p_body, true)});
  ASSERT_TRUE(meshed.objects()[0].mesh);
  const auto c_box = CollisionWorld(boxed, g).check(home);
  ASSERT_TRUE(c_box) << "the ring's box holds the gripper";
  EXPECT_EQ(c_box->obstacle, "ring");
  for (bool padded : {false, true}) {
    const auto c = CollisionWorld(meshed, g).check(home, {}, padded);
    EXPECT_FALSE(c) << (padded ? "padded: " : "") << "the gripper passes through the ring's hole, yet " << contact_words(*c);
  }
  // The ring moved 0.3 m sideways: its side bar runs through the gripper, and that is a contact.
  const auto across = with({ring_at(p_body + Vec3(0.3, 0, 0), true)});
  const auto c = CollisionWorld(across, g).check(home);
  ASSERT_TRUE(c) << "the ring's bar through the gripper";
  EXPECT_EQ(c->obstacle, "ring");
  EXPECT_EQ(c->part, "the gripper");
}

}  // namespace
}  // namespace mortar::execute
