// Verifies the symbolic planner against the paper's scenarios (section 4: 9 bricks in 3 layers,
// 5 parallel beams from the left edge) and the contract's rules: placements in the target's
// frame, eq. 1 offsets, build order bottom-up, pick order top-first, failures in words.
#include <gtest/gtest.h>

#include "plan_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply;
using testing::load;

TEST(Planner, PaperWallIsThreeCoursesOfThreeOnTable2) {
  const auto s = load("brick_wall.json");
  auto l = apply({}, testing::kPaperWall, s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 9u);
  const scene::Object& table = *s.find("Table_2");
  const double top = table.box().top_z();
  for (std::size_t i = 0; i < 9; ++i) {
    const auto& p = l->placements[i];
    const int course = static_cast<int>(i) / 3;
    EXPECT_NEAR(p.X_W_to.translation().z(), top + 0.0325 + course * 0.065, 1e-9) << p.object;
    EXPECT_LE(overhang(s.find(p.object)->box_at(p.X_W_to), table.box()), 0.0) << p.object;
  }
  // Each course runs left to right along Table_2's x, bricks end to end.
  EXPECT_NEAR(l->placements[1].X_W_to.translation().x() - l->placements[0].X_W_to.translation().x(), 0.215, 1e-9);
  EXPECT_NEAR(l->placements[3].X_W_to.translation().x(), l->placements[0].X_W_to.translation().x(), 1e-9);
}

TEST(Planner, MoveBackwardShiftsEveryPlaceAlongMinusYOfTheTable) {
  const auto s = load("brick_wall.json");
  auto a = apply({}, testing::kPaperWall, s);
  ASSERT_TRUE(a);
  auto b = apply(*a, R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "backward", "magnitude_m": 0.1}])", s);
  ASSERT_TRUE(b) << b.error().message();
  ASSERT_EQ(b->placements.size(), 9u);
  for (std::size_t i = 0; i < 9; ++i) {
    const Vec3 d = b->placements[i].X_W_to.translation() - a->placements[i].X_W_to.translation();
    EXPECT_TRUE(d.isApprox(Vec3(0, -0.1, 0), 1e-12)) << d.transpose();
    EXPECT_LT(rotation_error(b->placements[i].X_W_to, a->placements[i].X_W_to), 1e-12);
    EXPECT_LT(position_error(b->placements[i].X_W_from, a->placements[i].X_W_from), 1e-12);
  }
}

TEST(Planner, FramesChangeTheDirection) {
  const auto s = load("brick_wall.json");
  auto a = apply({}, testing::kPaperWall, s);
  ASSERT_TRUE(a);
  auto table = apply(*a, R"([{"op": "MOVE", "selection": {"by": "type", "type": "brick"}, "direction": "left", "amount": "slightly"}])", s);
  auto robot = apply(*a, R"([{"op": "MOVE", "selection": {"by": "type", "type": "brick"}, "direction": "left", "amount": "slightly", "frame": "robot"}])", s);
  ASSERT_TRUE(table && robot);
  const Vec3 dt = table->placements[0].X_W_to.translation() - a->placements[0].X_W_to.translation();
  const Vec3 dr = robot->placements[0].X_W_to.translation() - a->placements[0].X_W_to.translation();
  EXPECT_TRUE(dt.isApprox(Vec3(-0.02, 0, 0), 1e-12)) << dt.transpose();  // Table_2's −x
  EXPECT_TRUE(dr.isApprox(Vec3(0, 0.02, 0), 1e-12)) << dr.transpose();   // robot's +y
}

TEST(Planner, TooFarOffTheTableIsInfeasibleWithTheObjectNamed) {
  const auto s = load("brick_wall.json");
  auto a = apply({}, testing::kPaperWall, s);
  ASSERT_TRUE(a);
  auto b = apply(*a, R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "backward", "magnitude_m": 0.3}])", s);
  ASSERT_FALSE(b);
  EXPECT_EQ(b.error().code(), ErrorCode::kInfeasible);
  EXPECT_NE(b.error().message().find("over the front edge of Table_2"), std::string::npos) << b.error().message();
  EXPECT_FALSE(b.error().subject().empty());
}

TEST(Planner, NotEnoughBricksSaysHowManyThereAre) {
  const auto s = load("brick_wall.json");
  auto b = apply({}, R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "layers": 4, "per_layer": 3}])", s);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message().find("There are only 9 bricks left on Table_1"), std::string::npos) << b.error().message();
  EXPECT_NE(b.error().message().find("needs 12"), std::string::npos);
}

TEST(Planner, PaperBeamsAreParallelEvenFromTheLeftEdge) {
  const auto s = load("timber_beams.json");
  auto l = apply({}, testing::kPaperBeams, s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 5u);
  EXPECT_EQ(l->placements[0].object, "beam_5");  // top of the pile first
  EXPECT_EQ(l->placements[4].object, "beam_1");
  const scene::Object& t = *s.find("Assembly_Table");
  const Pose X_TW = t.X_WO.inverse();
  double prev = -1e9, pitch = -1;
  for (const auto& p : l->placements) {
    const Vec3 q = X_TW * p.X_W_to.translation();
    if (prev > -1e8) {
      const double d = q.x() - prev;
      if (pitch < 0) pitch = d;
      EXPECT_NEAR(d, pitch, 1e-9);
    }
    prev = q.x();
    // parallel: the long side runs front to back, across the row
    EXPECT_NEAR(std::abs(std::sin(yaw_of(p.X_W_to.linear()))), 1.0, 1e-9);
  }
  const Vec3 first = X_TW * l->placements[0].X_W_to.translation();
  EXPECT_NEAR(first.x() - 0.089 / 2, -0.6 + 0.005, 1e-9);  // flush with the left edge
}

TEST(Planner, RotateAllBeamsGivesAValidLayout) {
  const auto s = load("timber_beams.json");
  auto a = apply({}, testing::kPaperBeams, s);
  ASSERT_TRUE(a);
  auto b = apply(*a, R"([{"op": "ROTATE", "selection": {"by": "type", "type": "beam"}, "angle_deg": 90}])", s);
  ASSERT_TRUE(b) << b.error().message();
  for (std::size_t i = 0; i < 5; ++i) {
    const double turn = wrap_angle(yaw_of(b->placements[i].X_W_to.linear()) - yaw_of(a->placements[i].X_W_to.linear()));
    EXPECT_NEAR(std::abs(std::sin(turn)), 1.0, 1e-9);  // 90° mod 180 (a beam is symmetric)
  }
}

TEST(Planner, GridStackAndPlace) {
  const auto s = load("brick_wall.json");
  auto g = apply({}, R"([{"op": "GRID", "source": "Table_1", "target": "Table_2", "rows": 3, "columns": 3}])", s);
  ASSERT_TRUE(g) << g.error().message();
  EXPECT_EQ(g->placements.size(), 9u);
  auto st = apply({}, R"([{"op": "STACK", "source": "Table_1", "target": "Table_2", "count": 4}])", s);
  ASSERT_TRUE(st) << st.error().message();
  EXPECT_NEAR(st->placements[3].X_W_to.translation().z() - st->placements[0].X_W_to.translation().z(), 3 * 0.065, 1e-9);
  auto on = apply({}, R"([{"op": "PLACE", "objects": ["brick_1"], "on_top_of": "brick_2"}])", s);
  ASSERT_TRUE(on) << on.error().message();
  EXPECT_NEAR(on->placements[0].X_W_to.translation().z(), s.find("brick_2")->X_WO.translation().z() + 0.065, 1e-9);
  auto beside = apply({}, R"([{"op": "PLACE", "objects": ["brick_1"], "target": "Table_2", "anchor": "left_side"}])", s);
  ASSERT_TRUE(beside) << beside.error().message();
  EXPECT_LT((s.find("Table_2")->X_WO.inverse() * beside->placements[0].X_W_to.translation()).x(), 0);
}

TEST(Planner, AlignFlushWithAnEdge) {
  const auto s = load("brick_wall.json");
  auto a = apply({}, testing::kPaperWall, s);
  auto b = apply(*a, R"([{"op": "ALIGN", "selection": {"by": "task", "task": "WALL"}, "to": "back_edge"}])", s);
  ASSERT_TRUE(b) << b.error().message();
  const Vec3 q = s.find("Table_2")->X_WO.inverse() * b->placements[0].X_W_to.translation();
  EXPECT_NEAR(q.y() + 0.1025 / 2, 0.3, 1e-9);  // flush is touching: the gap is 0 (CONTRACT §2)
}

TEST(Planner, RefinementWithoutAPlanIsExplained) {
  const auto s = load("brick_wall.json");
  auto b = apply({}, R"([{"op": "MOVE", "selection": {"by": "task", "task": "WALL"}, "direction": "left", "magnitude_m": 0.1}])", s);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message().find("There is no wall in the plan yet"), std::string::npos);
}

}  // namespace
}  // namespace mortar::plan
