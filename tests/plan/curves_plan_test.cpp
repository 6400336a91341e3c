// Verifies the planner's ARC and STEPPED expansions against geometry computed here from the
// placed boxes: a curved wall's joints (inside ≥ 0.5 mm, outside ≤ 12 mm, measured between the
// neighbours' corners), the count, radius or angle derived from the other two, refusals that
// name what would fit, pyramids centred course on course, stairs one object higher per step, a
// racked end half an object back per course, and MOVE / ROTATE / ALIGN on the results.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "plan_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply;
using testing::load;

const scene::Scene& curved() {
  static const scene::Scene s = load("curved_site.json");
  return s;
}
const scene::Scene& paper() {
  static const scene::Scene s = load("brick_wall.json");
  return s;
}

std::string refusal(const std::string& program, const scene::Scene& s) {
  auto l = apply(Layout{}, program, s);
  EXPECT_FALSE(l) << "planned: " << program;
  return l ? std::string() : l.error().message();
}

// The bottom corners of a placed box in the world (x, y).
std::vector<Eigen::Vector2d> corners(const Placement& p, const scene::Scene& s) {
  const Vec3 h = s.find(p.object)->size / 2;
  std::vector<Eigen::Vector2d> out;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) out.push_back((p.X_W_to * Vec3(sx * h.x(), sy * h.y(), 0)).head<2>());
  }
  return out;
}

// Inside and outside joints between neighbours along a curved course about `centre`: the
// distance between their two corners nearest (farthest from) the centre that face each other.
std::pair<double, double> joints(const Placement& a, const Placement& b, const Eigen::Vector2d& centre,
                                 const scene::Scene& s) {
  auto by_radius = [&](std::vector<Eigen::Vector2d> c) {
    std::sort(c.begin(), c.end(), [&](const auto& p, const auto& q) { return (p - centre).norm() < (q - centre).norm(); });
    return c;
  };
  const auto ca = by_radius(corners(a, s)), cb = by_radius(corners(b, s));
  auto nearest = [](const Eigen::Vector2d& p0, const Eigen::Vector2d& p1, const Eigen::Vector2d& q0, const Eigen::Vector2d& q1) {
    return std::min({(p0 - q0).norm(), (p0 - q1).norm(), (p1 - q0).norm(), (p1 - q1).norm()});
  };
  return {nearest(ca[0], ca[1], cb[0], cb[1]), nearest(ca[2], ca[3], cb[2], cb[3])};
}

// The centre of the circle through three placements.
Eigen::Vector2d circle_centre(const Layout& l) {
  const Eigen::Vector2d a = l.placements[0].X_W_to.translation().head<2>(), b = l.placements[1].X_W_to.translation().head<2>(),
                        c = l.placements[2].X_W_to.translation().head<2>();
  const double d = 2 * (a.x() * (b.y() - c.y()) + b.x() * (c.y() - a.y()) + c.x() * (a.y() - b.y()));
  return {(a.squaredNorm() * (b.y() - c.y()) + b.squaredNorm() * (c.y() - a.y()) + c.squaredNorm() * (a.y() - b.y())) / d,
          (a.squaredNorm() * (c.x() - b.x()) + b.squaredNorm() * (a.x() - c.x()) + c.squaredNorm() * (b.x() - a.x())) / d};
}

// Placements sorted by their angle about the centre.
std::vector<Placement> around(const Layout& l, const Eigen::Vector2d& centre) {
  std::vector<Placement> ps = l.placements;
  std::sort(ps.begin(), ps.end(), [&](const Placement& p, const Placement& q) {
    const Eigen::Vector2d u = p.X_W_to.translation().head<2>() - centre, v = q.X_W_to.translation().head<2>() - centre;
    return std::atan2(u.y(), u.x()) < std::atan2(v.y(), v.x());
  });
  return ps;
}

TEST(ArcPlan, QuarterCircleOfTwelveKeepsTheJointLimit) {
  auto l = apply(Layout{}, R"([{"op":"ARC","target":"Curve_Table","object_type":"brick","count":12,"angle_deg":90}])", curved());
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 12u);
  const Eigen::Vector2d c = circle_centre(*l);
  const auto ps = around(*l, c);
  // The table's front edge faces the robot: the arc curves round the robot's base.
  EXPECT_LT(c.norm(), 0.05) << "centre " << c.transpose();
  for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
    const auto [inside, outside] = joints(ps[i], ps[i + 1], c, curved());
    EXPECT_GE(inside, 0.0005 - 1e-6) << ps[i].object << " / " << ps[i + 1].object;
    EXPECT_LE(outside, 0.012 + 1e-6) << ps[i].object << " / " << ps[i + 1].object;
  }
  const Eigen::Vector2d u = ps.front().X_W_to.translation().head<2>() - c, v = ps.back().X_W_to.translation().head<2>() - c;
  EXPECT_NEAR(rad_to_deg(std::acos(u.normalized().dot(v.normalized()))), 90.0 * 11 / 12, 1e-6) << "first to last centre";
}

TEST(ArcPlan, RadiusAndAngleGiveTheCount) {
  // At 1.575 m the tightest count over a quarter circle is 12, its outside joints within 12 mm.
  auto l = apply(Layout{}, R"([{"op":"ARC","target":"Curve_Table","object_type":"brick","radius_m":1.575,"angle_deg":90}])", curved());
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 12u);
}

TEST(ArcPlan, TooTightACurveNamesTheRadiusThatFits) {
  const std::string m = refusal(R"([{"op":"ARC","target":"Curve_Table","object_type":"brick","radius_m":1.5,"angle_deg":90}])", curved());
  EXPECT_NE(m.find("on the outside face; joints may be at most 12 mm"), std::string::npos) << m;
  EXPECT_NE(m.find("A radius of 1.44 m takes 11 bricks"), std::string::npos) << m;
}

TEST(ArcPlan, TooFewBricksForTheTurnSayHowMany) {
  // Standard bricks, 102.5 mm thick: a quarter circle needs 14 to keep its joints within 12 mm.
  const std::string m = refusal(R"([{"op":"ARC","target":"Table_2","source":"Table_1","count":9,"angle_deg":90}])", paper());
  EXPECT_NE(m.find("A curved wall of 9 bricks"), std::string::npos) << m;
  EXPECT_NE(m.find("Use at least 14 bricks"), std::string::npos) << m;
}

TEST(ArcPlan, CountAndRadiusGiveTheAngleOfARow) {
  auto l = apply(Layout{}, R"([{"op":"ARC","target":"Curve_Table","object_type":"brick","count":8,"radius_m":1.0,"form":"row"}])", curved());
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 8u);
  const Eigen::Vector2d c = circle_centre(*l);
  const auto ps = around(*l, c);
  for (const auto& p : ps) EXPECT_NEAR((p.X_W_to.translation().head<2>() - c).norm(), 1.0, 1e-6) << p.object;
  for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
    EXPECT_NEAR(joints(ps[i], ps[i + 1], c, curved()).first, 0.02, 1e-6) << "the row's gap at the inside corners";
  }
}

TEST(ArcPlan, MoreThanAFullCircleIsRefused) {
  const std::string m = refusal(R"([{"op":"ARC","target":"Work_Table","object_type":"block","count":12,"radius_m":0.2,"form":"row"}])", curved());
  EXPECT_NE(m.find("more than a full circle: at most"), std::string::npos) << m;
}

TEST(ArcPlan, RingClosesWithEqualGaps) {
  auto l = apply(Layout{}, R"([{"op":"ARC","target":"Work_Table","object_type":"block","count":12,"angle_deg":360,"form":"row"}])", curved());
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 12u);
  const Eigen::Vector2d c = circle_centre(*l);
  auto ps = around(*l, c);
  ps.push_back(ps.front());
  for (std::size_t i = 0; i + 1 < ps.size(); ++i) {
    EXPECT_NEAR(joints(ps[i], ps[i + 1], c, curved()).first, 0.02, 1e-6) << ps[i].object;
  }
}

TEST(ArcPlan, MoveRotateAndAlignTheCurvedWall) {
  const std::string arc = R"({"op":"ARC","target":"Curve_Table","object_type":"brick","count":12,"angle_deg":90})";
  auto base = apply(Layout{}, "[" + arc + "]", curved());
  ASSERT_TRUE(base) << base.error().message();
  auto moved = apply(*base, R"([{"op":"MOVE","selection":{"by":"task","task":"ARC"},"direction":"backward","magnitude_m":0.05}])", curved());
  ASSERT_TRUE(moved) << moved.error().message();
  // Backward is toward the table's front edge, which faces the robot: world −x.
  const Vec3 d = moved->placements[0].X_W_to.translation() - base->placements[0].X_W_to.translation();
  EXPECT_NEAR(d.x(), -0.05, 1e-9);
  EXPECT_NEAR(d.y(), 0.0, 1e-9);
  auto turned = apply(*base, R"([{"op":"ROTATE","selection":{"by":"task","task":"ARC"},"angle_deg":3,"pivot":"group"}])", curved());
  ASSERT_TRUE(turned) << turned.error().message();
  EXPECT_NEAR(rad_to_deg(yaw_of(turned->placements[0].X_W_to.linear()) - yaw_of(base->placements[0].X_W_to.linear())), 3.0, 1e-6);
  auto aligned = apply(*base, R"([{"op":"ALIGN","selection":{"by":"task","task":"ARC"},"to":"front_edge"}])", curved());
  ASSERT_TRUE(aligned) << aligned.error().message();
  EXPECT_EQ(aligned->placements.size(), 12u);
}

TEST(ArcPlan, TheWallNamesTheCurvedWallToo) {
  // "move the wall" after a curved wall: the task noun WALL finds the ARC, as it finds a WALL.
  auto base = apply(Layout{}, R"([{"op":"ARC","target":"Curve_Table","object_type":"brick","count":12,"angle_deg":90}])", curved());
  ASSERT_TRUE(base) << base.error().message();
  auto moved = apply(*base, R"([{"op":"MOVE","selection":{"by":"task","task":"WALL"},"direction":"left","magnitude_m":0.05}])", curved());
  ASSERT_TRUE(moved) << moved.error().message();
  ASSERT_EQ(moved->placements.size(), 12u);
  for (std::size_t i = 0; i < 12; ++i) {
    const Vec3 d = moved->placements[i].X_W_to.translation() - base->placements[i].X_W_to.translation();
    EXPECT_NEAR(d.norm(), 0.05, 1e-9) << moved->placements[i].object << " did not move with the wall";
  }
}

TEST(SteppedPlan, PyramidCoursesShrinkByOneAndStayCentred) {
  auto l = apply(Layout{}, R"([{"op":"STEPPED","shape":"pyramid","source":"Table_1","target":"Table_2","base":3}])", paper());
  ASSERT_TRUE(l) << l.error().message();
  std::map<long, std::vector<double>> xs;  // course height [mm] → centres along the table
  for (const auto& p : l->placements) xs[std::lround(p.X_W_to.translation().z() * 1000)].push_back(p.X_W_to.translation().x());
  ASSERT_EQ(xs.size(), 3u);
  std::size_t want = 3;
  double mid = 0.0;
  for (const auto& [z, v] : xs) {
    EXPECT_EQ(v.size(), want--) << "course at " << z << " mm";
    double m = 0.0;
    for (double x : v) m += x;
    m /= static_cast<double>(v.size());
    if (want == 2) mid = m;
    EXPECT_NEAR(m, mid, 1e-9) << "course at " << z << " mm is off centre";
  }
  // Bottom course first.
  for (std::size_t i = 0; i + 1 < l->placements.size(); ++i) {
    EXPECT_LE(l->placements[i].X_W_to.translation().z(), l->placements[i + 1].X_W_to.translation().z() + 1e-9);
  }
}

TEST(SteppedPlan, StairsRiseOneObjectPerStep) {
  auto l = apply(Layout{}, R"([{"op":"STEPPED","shape":"stairs","source":"Table_1","target":"Table_2","steps":3}])", paper());
  ASSERT_TRUE(l) << l.error().message();
  std::map<long, int> per_column;  // column centre [mm] → objects in it
  for (const auto& p : l->placements) ++per_column[std::lround(p.X_W_to.translation().x() * 1000)];
  ASSERT_EQ(per_column.size(), 3u);
  int step = 1;
  for (const auto& [x, n] : per_column) EXPECT_EQ(n, step++) << "the column at x = " << x << " mm";
}

TEST(SteppedPlan, RackedEndStepsBackOneBrickPerCourse) {
  auto l = apply(Layout{}, R"([{"op":"STEPPED","shape":"racked_end","source":"Table_1","target":"Table_2","base":3,"layers":3}])", paper());
  ASSERT_TRUE(l) << l.error().message();
  EXPECT_EQ(l->placements.size(), 6u);
  std::map<long, double> left;  // course height → its leftmost centre
  for (const auto& p : l->placements) {
    const long z = std::lround(p.X_W_to.translation().z() * 1000);
    left[z] = left.count(z) ? std::min(left[z], p.X_W_to.translation().x()) : p.X_W_to.translation().x();
  }
  ASSERT_EQ(left.size(), 3u);
  double prev = -1e9;
  for (const auto& [z, x] : left) {
    if (prev > -1e8) {
      EXPECT_NEAR(x - prev, 0.215, 1e-9) << "course at " << z << " mm";
    }
    prev = x;
  }
}

TEST(SteppedPlan, ACountThatMakesNoWholePyramidIsRefused) {
  const std::string m = refusal(R"([{"op":"STEPPED","shape":"pyramid","source":"Table_1","target":"Table_2","count":7}])", paper());
  EXPECT_NE(m.find("7 bricks do not make a pyramid with every course whole: 6 bricks or 10 bricks do."), std::string::npos) << m;
}

TEST(SteppedPlan, MoveThePyramid) {
  auto base = apply(Layout{}, R"([{"op":"STEPPED","shape":"pyramid","source":"Table_1","target":"Table_2","count":6}])", paper());
  ASSERT_TRUE(base) << base.error().message();
  auto moved = apply(*base, R"([{"op":"MOVE","selection":{"by":"task","task":"STEPPED"},"direction":"left","magnitude_m":0.05}])", paper());
  ASSERT_TRUE(moved) << moved.error().message();
  for (std::size_t i = 0; i < base->placements.size(); ++i) {
    EXPECT_NEAR(moved->placements[i].X_W_to.translation().x() - base->placements[i].X_W_to.translation().x(), -0.05, 1e-9);
  }
}

}  // namespace
}  // namespace mortar::plan
