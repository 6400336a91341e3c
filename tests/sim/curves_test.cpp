// Verifies issue 14's curves and steps end to end, each case naming its scene and sentence: the
// built-in interpreter's program is planned (every motion within the joint limits and its FK
// the planned TCP pose), an ARC's objects stand tangent to one circle, the approved plan exports
// to KUKA KRL whose release points read back to the planned TCP poses (yaw included, 0.001°),
// and the MuJoCo physics check finds every object standing as planned.
#include <gtest/gtest.h>

#include <cmath>

#include "../execute/exec_fixture.hpp"
#include "mortar/export/export.hpp"
#include "mortar/export/krl.hpp"
#include "mortar/session/session.hpp"
#include "mortar/sim/simulate.hpp"

namespace mortar::sim {
namespace {

struct CurveCase {
  const char* name;
  const char* scene;  // under examples/scenes
  const char* said;
  std::size_t placements;
  bool arc;  // the objects stand tangent to one circle
};

void PrintTo(const CurveCase& c, std::ostream* os) { *os << c.scene << ": \"" << c.said << "\""; }

// Every placed object tangent to the circle through the centres: its long axis perpendicular
// to the line from the circle's centre (fitted from three of them) to its own centre.
void expect_tangent(const plan::Layout& layout) {
  ASSERT_GE(layout.placements.size(), 3u);
  auto xy = [&](std::size_t i) { return Eigen::Vector2d(layout.placements[i].X_W_to.translation().head<2>()); };
  const Eigen::Vector2d a = xy(0), b = xy(1), c = xy(2);
  // The circumcentre of a, b, c.
  const double d = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  ASSERT_GT(std::abs(d), 1e-9) << "the first three objects stand in a straight line";
  const double ux = (a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) + c.squaredNorm() * (a.y() - b.y())) / d;
  const double uy = (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) + c.squaredNorm() * (b.x() - a.x())) / d;
  const Eigen::Vector2d centre(ux, uy);
  const double r = (a - centre).norm();
  for (std::size_t i = 0; i < layout.placements.size(); ++i) {
    const auto& p = layout.placements[i];
    const Eigen::Vector2d radial = (xy(i) - centre).normalized();
    const Eigen::Vector2d long_axis = p.X_W_to.linear().col(0).head<2>().normalized();
    EXPECT_NEAR((xy(i) - centre).norm(), r, 1e-6) << p.object << " is off the circle";
    EXPECT_LT(std::abs(radial.dot(long_axis)), 1e-6) << p.object << " is not tangent to the curve";
  }
}

// The KRL program's keyframe points are the plan's TCP poses, rotation about z included.
void expect_krl_matches(const session::Session& s) {
  using namespace robot_program;
  auto p = generate(s, Format::kKrl, robot_program::Settings{}, Provenance{"curves", ""});
  ASSERT_TRUE(p) << p.error().message();
  ASSERT_EQ(p->files.size(), 2u);
  auto krl = read_krl(p->files[0].text, p->files[1].text);
  ASSERT_TRUE(krl) << krl.error().message();
  ASSERT_TRUE(krl->base.has_value());
  const Pose X_WB = krl_to_pose(*krl->base);
  auto json_program = generate(s, Format::kJson, robot_program::Settings{}, Provenance{"curves", ""});
  ASSERT_TRUE(json_program) << json_program.error().message();
  const nlohmann::json keyframes = nlohmann::json::parse(json_program->files[0].text)["keyframes"];
  const auto& motions = s.plan().motions;
  ASSERT_EQ(keyframes.size(), motions.size());
  for (std::size_t i = 0; i < motions.size(); ++i) {
    const KrlPoint* pt = krl->find(keyframes[i]["point"].get<std::string>());
    ASSERT_TRUE(pt != nullptr && !pt->axis) << "keyframe " << i + 1;
    const Pose X_WT = X_WB * krl_to_pose(pt->frame);
    EXPECT_LT(position_error(X_WT, motions[i].X_W_tcp), 1e-5) << pt->name << " (0.01 mm)";
    EXPECT_LT(rotation_error(X_WT, motions[i].X_W_tcp), deg_to_rad(0.001)) << pt->name << " (0.001°)";
  }
}

class Curves : public ::testing::TestWithParam<CurveCase> {};

TEST_P(Curves, PlannedExportedAndStanding) {
  const CurveCase& c = GetParam();
  session::Session s(execute::testing::load_example(c.scene));
  const robot::Arm arm = plan::make_arm(s.scene());
  const session::Turn& t = s.say(c.said);
  ASSERT_EQ(t.status, session::Status::kOk) << t.message;
  const auto& layout = s.plan().layout;
  ASSERT_EQ(layout.placements.size(), c.placements) << t.message;
  for (const plan::Motion& m : s.plan().motions) {
    EXPECT_TRUE(arm.model().within_limits(m.joints)) << m.object;
    EXPECT_LT(position_error(arm.tcp_pose(m.joints), m.X_W_tcp), 1e-6) << m.object;
  }
  if (c.arc) expect_tangent(layout);
  ASSERT_TRUE(s.approve().has_value());
  expect_krl_matches(s);
  const auto r = simulate(s.scene(), layout, s.plan().trajectory);
  ASSERT_TRUE(r) << r.error().message();
  EXPECT_TRUE(r->ok) << r->message;
  EXPECT_EQ(r->objects.size(), c.placements);
}

INSTANTIATE_TEST_SUITE_P(
    Issue14, Curves,
    ::testing::Values(
        CurveCase{"Pyramid", "brick_wall.json", "build a pyramid of 6 bricks on table 2", 6, false},
        CurveCase{"Stairs", "brick_wall.json", "build stairs of 3 steps on table 2", 6, false},
        CurveCase{"RackedEnd", "brick_wall.json", "racked wall on table 2, 3 courses, 3 bricks at the base", 6, false}),
    [](const auto& info) { return std::string(info.param.name); });

// The arcs in MuJoCo. They were thrown over (brick_1 tipped 17°, two blocks slid 11 and 43 mm)
// by phantom contacts from MuJoCo 2.2.2's box-box collider under objects turned on a table;
// src/sim/box_contacts.hpp drops them (tests/sim/box_contacts_test.cpp).
INSTANTIATE_TEST_SUITE_P(
    Issue14Arcs, Curves,
    ::testing::Values(
        CurveCase{"QuarterCircleWallOf12", "curved_site.json", "build a quarter-circle wall of 12 bricks on the curve table", 12, true},
        CurveCase{"RingOf12Blocks", "curved_site.json", "make a ring of 12 blocks on the work table", 12, true}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mortar::sim
