// Seeded property test of the gripper's jaws among small objects standing close (the tabletop
// layout of Language-Table and CALVIN: cubes of 4-6 cm, of different sizes, 3-5 cm apart, with a
// few taller blocks among them): every program either plans or fails with a sentence, and in
// every plan that is ok no sample, every 5 ms, has a jaw (at the opening it has then) cut into
// another object or the cell check fail (jaw_replay.hpp, independent of the planner's bookkeeping).
// MORTAR_PROPERTY_SAMPLES sets the number of random cells (default 10), MORTAR_SEED the seed.
#include <cstdio>
#include <random>

#include "../support/property.hpp"
#include "jaw_replay.hpp"

namespace mortar::execute {
namespace {

struct Case {
  scene::Scene scene;
  std::string program;
};

Case random_tabletop(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto between = [&](double a, double b) { return a + (b - a) * u(rng); };
  scene::RobotSetup robot;
  robot.X_FT = make_pose(Vec3(0, 0, 0.20));
  const double h = between(0.7, 0.8);
  const double a1 = between(-kPi, kPi), a2 = a1 + between(deg_to_rad(70), deg_to_rad(290));
  std::vector<scene::Object> objects;
  for (int k = 0; k < 2; ++k) {
    const double a = k == 0 ? a1 : a2, r = between(1.2, 1.4);
    scene::Object t;
    t.name = k == 0 ? "Supply" : "Work";
    t.type = "table";
    t.size = Vec3(0.8, 0.6, h);
    t.X_WO = make_pose(Vec3(r * std::cos(a), r * std::sin(a), h / 2), Vec3(0, 0, a + kPi / 2 + between(-0.4, 0.4)));
    objects.push_back(t);
  }
  const scene::Object supply = objects[0];
  // A 3 × 3 grid of cubes, some of its places taken by taller blocks the program leaves; the
  // cubes differ by up to 1 cm, so that the jaws open to other widths from pick to pick.
  const double side = between(0.04, 0.05), gap = between(0.03, 0.04), pitch = side + 0.01 + gap;
  int cubes = 0, talls = 0;
  for (int ix = -1; ix <= 1; ++ix) {
    for (int iy = -1; iy <= 1; ++iy) {
      const bool tall = u(rng) < 0.3;
      scene::Object b;
      b.name = (tall ? "pillar_" + std::to_string(++talls) : "cube_" + std::to_string(++cubes));
      b.type = tall ? "pillar" : "block";
      b.size = tall ? Vec3(side, side, between(0.08, 0.15)) : Vec3::Constant(side + between(0.0, 0.01));
      b.on = supply.name;
      const Vec3 p_T(ix * pitch + between(-0.005, 0.005), iy * pitch + between(-0.005, 0.005), h / 2 + b.size.z() / 2);
      b.X_WO = supply.X_WO * make_pose(p_T, Vec3(0, 0, between(-0.2, 0.2)));
      objects.push_back(b);
    }
  }
  const int count = 1 + static_cast<int>(rng() % std::max(1, std::min(3, cubes)));
  const std::string target = u(rng) < 0.5 ? "Work" : "Supply";  // the same surface: among the neighbours
  const std::string op = u(rng) < 0.5 ? "STACK" : "LINEAR";
  const std::string program = R"([{"op": ")" + op + R"(", "source": "Supply", "target": ")" + target +
                              R"(", "object_type": "block", "count": )" + std::to_string(count) + "}]";
  return {scene::Scene("tabletop", robot, objects), program};
}

TEST(JawProperty, NoSampleOfAnOkPlanHasAJawInAnotherObject) {
  const int n = mortar::testing::property_samples(10);
  const std::uint64_t seed = mortar::testing::property_seed(20261225);
  int planned = 0, narrow = 0, changes = 0;
  for (int k = 0; k < n; ++k) {
    std::mt19937 rng(static_cast<unsigned>(seed) + static_cast<unsigned>(k));
    Case c = random_tabletop(rng);
    SCOPED_TRACE(mortar::testing::trace(seed, k, n) + ": " + c.program);
    auto layout = testing::apply(c.program, c.scene);
    if (!layout) {
      EXPECT_FALSE(layout.error().message().empty());
      continue;
    }
    auto p = testing::plan_all(*layout, c.scene);
    if (!p) {
      EXPECT_FALSE(p.error().message().empty());
      EXPECT_NE(p.error().code(), ErrorCode::kInternal) << p.error().message();
      continue;
    }
    ++planned;
    const robot::GripperDescription g;
    for (std::size_t i = 0; i < p->layout.placements.size(); ++i) {
      const double open = g.opening(testing::across_jaws(*p, c.scene, i), false);
      narrow += open < g.max_opening;
      changes += i > 0 && open != g.opening(testing::across_jaws(*p, c.scene, i - 1), false);
    }
    EXPECT_EQ(testing::first_jaw_or_cell_hit(*p, c.scene, 0.005), "");
  }
  std::printf("planned %d of %d tabletop cells, %d picks with the jaws less than fully open, %d opening wider or "
              "narrower than the pick before\n", planned, n, narrow, changes);
  EXPECT_GE(planned, n / 3) << "only " << planned << " of " << n << " tabletop cells planned";
  EXPECT_GT(narrow, 0) << "the cells must exercise jaws open less than fully";
  EXPECT_GT(changes, 0) << "the cells must exercise jaws that change their opening between picks";
}

}  // namespace
}  // namespace mortar::execute
