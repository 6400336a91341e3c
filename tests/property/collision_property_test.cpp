// Seeded property test of the collision checker's newer kinds of contact, planted one kind at a
// time on every registered robot, each against an oracle built here with FCL directly:
//   - the arm folded onto itself (no scene object, the robot on a 3 m pedestal so that nothing
//     but itself is in reach): CollisionWorld::check() reports a robot part exactly when the
//     oracle finds two of the checked solid pairs overlapping;
//   - a carried brick swung against the arm: reported as the brick hitting an arm part exactly
//     when the oracle finds the brick overlapping an arm solid (not the jaws holding it);
//   - a keep-out zone planted on a robot part: reported as "the keep-out zone NAME", and the same
//     zone moved 1 m clear of the arm is not.
// The configurations are uniform within the joint limits; MORTAR_SEED and MORTAR_PROPERTY_SAMPLES
// (tests/support/property.hpp) set the seed and the number of configurations of each loop.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <random>

#include "mortar/execute/collision.hpp"
#include "mortar/execute/trajectory.hpp"
#include "mortar/robot/geometry_pairs.hpp"
#include "mortar/robot/registry.hpp"
#include "../support/property.hpp"

namespace mortar::execute {
namespace {

using Obj = fcl::CollisionObjectd;

std::unique_ptr<Obj> solid_object(const robot::Solid& s) {
  std::shared_ptr<fcl::CollisionGeometryd> g;
  if (s.shape == robot::Solid::Shape::kBox) {
    g = std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
  } else {
    g = std::make_shared<fcl::Capsuled>(s.radius(), s.length());
  }
  return std::make_unique<Obj>(g);
}

bool overlap(Obj& a, const Pose& Xa, Obj& b, const Pose& Xb) {
  a.setTransform(Xa);
  a.computeAABB();
  b.setTransform(Xb);
  b.computeAABB();
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(&a, &b, request, result);
  return result.isCollision();
}

robot::Joints random_q(const robot::RobotModel& model, std::mt19937& rng) {
  robot::Joints q{};
  for (std::size_t j = 0; j < robot::kAxes; ++j) {
    std::uniform_real_distribution<double> u(model.limits()[j].min, model.limits()[j].max);
    q[j] = u(rng);
  }
  return q;
}

struct Cell {
  scene::Scene scene;
  robot::RobotGeometry geometry;
};

// The robot on a 3 m pedestal with the scene's zones; nothing else in the cell.
Cell pedestal(const std::string& model, std::vector<scene::Zone> zones = {}) {
  scene::RobotSetup setup;
  setup.model = model;
  setup.X_WB = make_pose(Vec3(0, 0, 3.0));
  setup.X_FT = robot::robot_model(model).description().default_tool;
  scene::Scene s("pedestal", setup, {}, std::move(zones));
  auto g = make_geometry(s);
  return {std::move(s), std::move(g)};
}

// The solid poses in the world at q.
std::vector<Pose> poses(const Cell& c, const robot::Joints& q) {
  const auto X = c.geometry.frames(q);
  std::vector<Pose> out;
  for (const auto& s : c.geometry.solids()) {
    out.push_back(c.scene.robot().X_WB * X[static_cast<std::size_t>(s.frame)] * s.X_LS);
  }
  return out;
}

// The oracle's self-contact: any pair solid_pairs() leaves to check overlapping, unpadded.
bool self_contact(const Cell& c, const std::vector<Pose>& X, std::vector<std::unique_ptr<Obj>>& objs) {
  for (const auto& p : robot::solid_pairs(c.geometry, CollisionWorld::kDefaultMargin)) {
    if (p.relation != robot::PairRelation::kChecked) continue;
    if (overlap(*objs[p.a], X[p.a], *objs[p.b], X[p.b])) return true;
  }
  return false;
}

class PlantedContacts : public ::testing::TestWithParam<std::string> {};

TEST_P(PlantedContacts, TheArmFoldedOntoItselfIsCaughtAndNothingElseIs) {
  const Cell c = pedestal(GetParam());
  CollisionWorld w(c.scene, c.geometry);
  std::vector<std::unique_ptr<Obj>> objs;
  for (const auto& s : c.geometry.solids()) objs.push_back(solid_object(s));
  const int n = mortar::testing::property_samples(4000);
  const std::uint64_t seed = mortar::testing::property_seed(1301);
  std::mt19937 rng(static_cast<unsigned>(seed));
  int planted = 0, free = 0;
  for (int k = 0; k < n; ++k) {
    const robot::Joints q = random_q(robot::robot_model(GetParam()), rng);
    const bool oracle = self_contact(c, poses(c, q), objs);
    const auto got = w.check(q);
    if (oracle) {
      ++planted;
      ASSERT_TRUE(got) << mortar::testing::trace(seed, k, n) << ": the arm overlaps itself but the checker saw nothing";
      EXPECT_EQ(got->kind, Contact::Obstacle::kRobot) << contact_words(*got);
      EXPECT_EQ(got->obstacle.rfind("the ", 0), 0u) << got->obstacle;
    } else {
      ++free;
      EXPECT_FALSE(got) << mortar::testing::trace(seed, k, n) << ": nothing overlaps, yet " << contact_words(*got);
    }
  }
  std::printf("%s: %d folded configurations caught, %d free ones passed\n", GetParam().c_str(), planted, free);
  EXPECT_GT(planted, n / 200) << "the seed must plant self-collisions";
  EXPECT_GT(free, n / 200);
}

TEST_P(PlantedContacts, TheCarriedBrickAgainstTheArmIsCaught) {
  const Cell c = pedestal(GetParam());
  std::vector<std::unique_ptr<Obj>> objs;
  for (const auto& s : c.geometry.solids()) objs.push_back(solid_object(s));
  // A brick hanging under the TCP, 1 mm clear of the jaws' pads, shrunk as the checker shrinks.
  const Vec3 brick(0.215, 0.1025, 0.065);
  const Pose X_TO = make_pose(Vec3(0, 0, brick.z() / 2));
  const Vec3 held = brick - Vec3::Constant(2 * CollisionWorld::kDefaultShrink);
  scene::Object b;
  b.name = "brick_1";
  b.type = "brick";
  b.size = brick;
  b.X_WO = make_pose(Vec3(5, 5, 0.1));
  scene::Scene with_brick("pedestal", c.scene.robot(), {b});
  const auto g = make_geometry(with_brick);
  CollisionWorld wb(with_brick, g);
  wb.attach(0, X_TO);
  Obj load(std::make_shared<fcl::Boxd>(held.x(), held.y(), held.z()));
  const int n = mortar::testing::property_samples(10000);
  const std::uint64_t seed = mortar::testing::property_seed(1302);
  std::mt19937 rng(static_cast<unsigned>(seed));
  int planted = 0;
  const auto& limits = robot::robot_model(GetParam()).limits();
  for (int k = 0; k < n; ++k) {
    robot::Joints q = random_q(robot::robot_model(GetParam()), rng);
    // Every other sample bends the wrist far (the outer 40 % of axis 5's range), where the load
    // swings back toward the arm.
    if (k % 2 == 1) {
      std::uniform_real_distribution<double> u(0.6, 1.0);
      q[4] = rng() % 2 ? limits[4].max * u(rng) : limits[4].min * u(rng);
    }
    const auto X = poses(c, q);
    if (self_contact(c, X, objs)) continue;  // only the load's contacts here
    const Pose X_WO = c.scene.robot().X_WB * c.geometry.frames(q)[robot::kFlangeFrame] * c.geometry.X_FT() * X_TO;
    bool oracle = false;
    for (std::size_t i = 0; i < objs.size() && !oracle; ++i) {
      if (!c.geometry.solids()[i].jaw) oracle = overlap(*objs[i], X[i], load, X_WO);
    }
    const auto got = wb.check(q);
    if (oracle) {
      ++planted;
      ASSERT_TRUE(got) << mortar::testing::trace(seed, k, n) << ": the brick overlaps the arm but the checker saw nothing";
      EXPECT_TRUE(got->carried);
      EXPECT_EQ(got->kind, Contact::Obstacle::kRobot);
      EXPECT_EQ(got->what, "the brick in the gripper");
      EXPECT_EQ(contact_words(*got).rfind("the brick in the gripper would hit the ", 0), 0u) << contact_words(*got);
    } else {
      EXPECT_FALSE(got) << mortar::testing::trace(seed, k, n) << ": nothing overlaps, yet " << contact_words(*got);
    }
  }
  std::printf("%s: %d configurations with the brick against the arm caught\n", GetParam().c_str(), planted);
  EXPECT_GE(planted, n / 2000) << "the seed must plant load-against-arm contacts";
}

TEST_P(PlantedContacts, AKeepOutZoneOnAnyPartIsCaughtAndNamed) {
  const Cell c0 = pedestal(GetParam());
  std::vector<std::unique_ptr<Obj>> objs;
  for (const auto& s : c0.geometry.solids()) objs.push_back(solid_object(s));
  const int n = mortar::testing::property_samples(300);
  const std::uint64_t seed = mortar::testing::property_seed(1303);
  std::mt19937 rng(static_cast<unsigned>(seed));
  int planted = 0;
  for (int k = 0; k < n; ++k) {
    const robot::Joints q = random_q(robot::robot_model(GetParam()), rng);
    const auto X = poses(c0, q);
    if (self_contact(c0, X, objs)) continue;
    const std::size_t part = rng() % X.size();
    scene::Zone z;
    z.name = "cabinet";
    z.kind = scene::ZoneKind::kKeepOut;
    z.size = Vec3::Constant(0.05);
    z.X_WZ = make_pose(X[part].translation());
    const Cell on = pedestal(GetParam(), {z});
    CollisionWorld w(on.scene, on.geometry);
    const auto got = w.check(q);
    ASSERT_TRUE(got) << mortar::testing::trace(seed, k, n) << ": a zone on " << c0.geometry.solids()[part].name << " was not seen";
    EXPECT_EQ(got->kind, Contact::Obstacle::kZone);
    EXPECT_EQ(got->obstacle, "the keep-out zone cabinet");
    EXPECT_NE(contact_words(*got).find(" would enter the keep-out zone cabinet"), std::string::npos);
    ++planted;
    // The same zone far below the pedestal's reach, and a reduced-speed zone on the part: free.
    z.X_WZ = make_pose(Vec3(0, 0, -2.0));
    scene::Zone slow = z;
    slow.name = "walkway";
    slow.kind = scene::ZoneKind::kReducedSpeed;
    slow.max_tcp_speed = 0.25;
    slow.X_WZ = make_pose(X[part].translation());
    const Cell off = pedestal(GetParam(), {z, slow});
    CollisionWorld w_off(off.scene, off.geometry);
    const auto none = w_off.check(q);
    EXPECT_FALSE(none) << contact_words(*none);
  }
  EXPECT_GT(planted, n / 3);
}

INSTANTIATE_TEST_SUITE_P(EveryRobot, PlantedContacts, ::testing::ValuesIn(robot::known_robots()));

}  // namespace
}  // namespace mortar::execute
