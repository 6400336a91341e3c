// Seeded property test of the collision checks' clearance bounds: two worlds of the same cell,
// one with the bounds and one with every query exact, walk the same random joint paths (steps
// as small as the planner's samples, so the bounds are reused, and large jumps, so they are
// not) through cells with obstacles planted at a few centimetres from the arm's solids: near
// misses and hits. At every configuration, padded and not, with and without allowed contacts,
// carrying a load or not, the two must give the same answer and name the same contact; the
// bounds must have answered thousands of queries, and hits and misses both occur.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "exec_fixture.hpp"
#include "mortar/robot/registry.hpp"

namespace mortar::execute {
namespace {

using robot::Joints;

scene::Object block(const std::string& name, const Vec3& size, const Pose& X_WO) {
  scene::Object o;
  o.name = name;
  o.type = "block";
  o.size = size;
  o.X_WO = X_WO;
  return o;
}

struct Walk {
  std::vector<Joints> q;
  std::vector<int> event;  // 0: none; 1: attach object 0; 2: detach it; 3: move object 1
};

// A random path: runs of small steps (≤ 1° per joint) broken by jumps.
Walk random_walk(std::mt19937& rng, const robot::RobotModel& model, int steps) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Walk w;
  Joints q = model.home();
  for (int k = 0; k < steps; ++k) {
    const bool jump = rng() % 40 == 0;
    for (std::size_t j = 0; j < q.size(); ++j) {
      const auto& lim = model.limits()[j];
      const double step = jump ? 0.6 * u(rng) : deg_to_rad(1.0) * u(rng);
      // Within 0.8 rad of home (A1 anywhere): the arm seldom folds onto itself or the floor.
      const double home = model.home()[j], span = j == 0 ? 2.5 : 0.8;
      q[j] = std::clamp(q[j] + step, std::max(lim.min, home - span), std::min(lim.max, home + span));
    }
    w.q.push_back(q);
    const unsigned e = rng() % 100;
    w.event.push_back(e < 2 ? 1 : e < 4 ? 2 : e < 5 ? 3 : 0);
  }
  return w;
}

// Obstacles planted beside the solids of the arm at configurations along the walk, each a few
// centimetres from a solid's surface or into it.
// `gap`: the range of the obstacles' distances from the solid's surface (negative: into it) [m].
struct Gaps {
  double lo = -0.02, hi = 0.06;
  double side_lo = 0.02, side_hi = 0.05;
};

scene::Scene planted_cell(std::mt19937& rng, const robot::RobotGeometry& g, const Walk& w, const scene::RobotSetup& r,
                          const Gaps& gaps) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<scene::Object> objects;
  objects.push_back(block("load", Vec3(0.2, 0.1, 0.06), make_pose(Vec3(3, 3, 0.03))));
  objects.push_back(block("mover", Vec3(0.1, 0.1, 0.1), make_pose(Vec3(-3, 3, 0.05))));
  const auto& solids = g.solids();
  for (int k = 0; k < 10; ++k) {
    const Joints& q = w.q[rng() % w.q.size()];
    const auto frames = g.frames(q);
    const robot::Solid& s = solids[rng() % solids.size()];
    if (s.frame < 3) continue;  // the base, the column and the link arm hardly move: no cell would be free
    const Pose X_WS = r.X_WB * frames[static_cast<std::size_t>(s.frame)] * s.X_LS;
    const double reach = s.shape == robot::Solid::Shape::kBox ? s.size.maxCoeff() / 2 : s.radius();
    Vec3 dir(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
    dir.normalize();
    const double side = gaps.side_lo + (gaps.side_hi - gaps.side_lo) * u(rng);
    const double gap = gaps.lo + (gaps.hi - gaps.lo) * u(rng);
    const Vec3 centre = X_WS.translation() + dir * (reach + side / 2 + gap);
    objects.push_back(block("planted_" + std::to_string(k), Vec3::Constant(side),
                            make_pose(centre, Vec3(u(rng), u(rng), u(rng)))));
  }
  return scene::Scene("planted", r, std::move(objects));
}

struct Tally {
  std::size_t hits = 0, misses = 0, skips = 0, exact = 0, certified = 0, mapped = 0;
};

// Walks `cells` random cells with obstacles at `gaps` from the arm; both worlds must agree.
Tally walk_cells(std::mt19937& rng, int cells, const Gaps& gaps) {
  Tally t;
  const auto& model = robot::robot_model("kuka_kr60_3");
  scene::RobotSetup setup;
  setup.X_FT = make_pose(Vec3(0, 0, 0.2));
  for (int cell = 0; cell < cells; ++cell) {
    const Walk w = random_walk(rng, model, 600);
    const scene::Scene probe_scene("empty", setup, {});
    const auto g = make_geometry(probe_scene);
    const scene::Scene s = planted_cell(rng, g, w, setup, gaps);
    CollisionWorld fast(s, g), slow(s, g);
    slow.use_clearance_bounds(false);
    const Pose X_TO = make_pose(Vec3(0, 0, 0.03));
    for (std::size_t k = 0; k < w.q.size(); ++k) {
      switch (w.event[k]) {
        case 1:
          fast.attach(0, X_TO);
          slow.attach(0, X_TO);
          break;
        case 2:
          fast.detach(make_pose(Vec3(3, 3, 0.03)));
          slow.detach(make_pose(Vec3(3, 3, 0.03)));
          break;
        case 3: {
          const Pose X = make_pose(Vec3(1.0 + 0.5 * (rng() % 3), -0.5 + 0.5 * (rng() % 3), 0.8 + 0.3 * (rng() % 3)));
          fast.move_object(1, X);
          slow.move_object(1, X);
          break;
        }
        default: break;
      }
      Allowed allowed;
      if (k % 7 == 0) allowed.gripper = {2, 3};
      if (k % 5 == 0) allowed.carried = {4};
      for (bool padded : {true, false}) {
        const auto a = fast.check(w.q[k], allowed, padded);
        const auto b = slow.check(w.q[k], allowed, padded);
        EXPECT_EQ(a.has_value(), b.has_value())
            << "cell " << cell << ", step " << k << (padded ? " (padded)" : "") << ": the exact test says "
            << (b ? contact_words(*b) : std::string("clear")) << ", the bounds "
            << (a ? contact_words(*a) : std::string("clear"));
        if (a.has_value() != b.has_value()) return t;
        if (b) {
          EXPECT_EQ(a->part, b->part) << "cell " << cell << ", step " << k;
          EXPECT_EQ(a->obstacle, b->obstacle) << "cell " << cell << ", step " << k;
          ++t.hits;
        } else {
          ++t.misses;
        }
      }
    }
    t.skips += fast.bound_skips();
    t.exact += fast.exact_queries();
    t.certified += fast.certified();
    t.mapped += fast.map_bounds();
    EXPECT_EQ(slow.bound_skips(), 0u);
  }
  return t;
}

TEST(ClearanceBounds, NeverAnswerOtherwiseThanTheExactTest) {
  std::mt19937 rng(20261224);
  const Tally t = walk_cells(rng, 12, Gaps{});
  const auto [hits, misses, skips, exact, certified, mapped] = t;
  // The walks must exercise both answers and the bounds themselves.
  EXPECT_GT(hits, 1000u);
  EXPECT_GT(misses, 1000u);
  EXPECT_GT(skips, 2000u) << "the bounds answered " << skips << " queries, the exact test " << exact;
  EXPECT_GT(certified, 500u) << "whole configurations answered by a certificate";
  std::printf("%zu hits, %zu clear; the bounds answered %zu queries (%zu fresh from the map) and %zu whole configurations, the exact test %zu queries\n",
              hits, misses, skips, mapped, certified, exact);
}

// Obstacles from 5 to 45 cm off the arm, where the clearance map gives the bounds (decimetres,
// certificates that last many samples), and a few into it.
TEST(ClearanceBounds, FarObstaclesTheMapAnswersForAreNeverMissed) {
  std::mt19937 rng(20261225);
  Gaps far;
  far.lo = -0.03;
  far.hi = 0.45;
  far.side_lo = 0.03;
  far.side_hi = 0.25;
  const Tally t = walk_cells(rng, 12, far);
  // The floors only prove the walk reaches the map and the certificates (the soundness is checked
  // query by query inside it); the counts move with the compiler's floating point (g++ 541 whole
  // configurations, the Clang sanitizer build 445), so they sit well below either.
  EXPECT_GT(t.hits, 500u);
  EXPECT_GT(t.misses, 1000u);
  EXPECT_GT(t.mapped, 1000u) << "the map gave " << t.mapped << " bounds";
  EXPECT_GT(t.certified, 250u);
  std::printf("%zu hits, %zu clear; the bounds answered %zu queries (%zu fresh from the map) and %zu whole configurations, the exact test %zu queries\n",
              t.hits, t.misses, t.skips, t.mapped, t.certified, t.exact);
}

// The bounds only ever answer as the exact test would, so the paper's plans come out the same
// with them and without, to the last sample.
TEST(ClearanceBounds, PaperPlansAreTheSameWithAndWithout) {
  for (const auto& [file, program] : {std::pair{"brick_wall.json", testing::kPaperWall},
                                      std::pair{"timber_beams.json", testing::kPaperBeams}}) {
    const auto s = testing::load_example(file);
    auto layout = testing::apply(program, s);
    ASSERT_TRUE(layout) << layout.error().message();
    Settings exact;
    exact.clearance_bounds = false;
    auto a = testing::plan_all(*layout, s);
    auto b = testing::plan_all(*layout, s, exact);
    ASSERT_TRUE(a && b) << file;
    EXPECT_EQ(a->trajectory.checked_samples, b->trajectory.checked_samples) << file;
    EXPECT_EQ(trajectory_to_json(a->trajectory, 0.05), trajectory_to_json(b->trajectory, 0.05)) << file;
  }
}

}  // namespace
}  // namespace mortar::execute
