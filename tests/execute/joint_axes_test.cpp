// The collision checks' certificates charge each item the reach from each joint's axis it has
// at the certificate's configuration (src/execute/joint_axes.hpp). Seeded: for every robot,
// every solid of it and points on a sphere about the solid's centre, the point must move from
// q to q' by no more than Σ_j reach_j·|Δq_j| over the joints that carry it, both in the base
// frame and relative to the frame of an earlier body (a self pair, the load against a solid).
#include <gtest/gtest.h>

#include <random>

#include "joint_axes.hpp"
#include "mortar/robot/geometry_pairs.hpp"
#include "mortar/robot/registry.hpp"

namespace mortar::execute::internal {
namespace {

using robot::Joints;

Joints random_joints(std::mt19937& rng, const robot::RobotModel& model) {
  Joints q{};
  for (std::size_t j = 0; j < q.size(); ++j) {
    std::uniform_real_distribution<double> u(model.limits()[j].min, model.limits()[j].max);
    q[j] = u(rng);
  }
  return q;
}

// q moved: by a small turn of one joint (where a chord is nearly the arc), or of a few, or anywhere.
Joints moved(std::mt19937& rng, const robot::RobotModel& model, const Joints& q, int kind) {
  std::uniform_real_distribution<double> small(-0.02, 0.02);
  std::uniform_int_distribution<int> axis(0, robot::kAxes - 1);
  Joints out = q;
  if (kind == 0) {
    out[static_cast<std::size_t>(axis(rng))] += small(rng);
  } else if (kind == 1) {
    for (double& x : out) x += 10.0 * small(rng);
  } else {
    out = random_joints(rng, model);
  }
  return out;
}

TEST(JointAxes, NoPointOfASphereMovesFartherThanItsReachAtTheStartCharges) {
  std::mt19937 rng(20261225);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t tested = 0, tight = 0;
  for (const std::string& name : robot::known_robots()) {
    const robot::RobotModel& model = robot::robot_model(name);
    const robot::RobotGeometry g(model.description(), model.description().default_tool);
    std::array<Vec3, robot::kAxes> unit{};
    for (std::size_t j = 0; j < unit.size(); ++j) unit[j] = g.joints()[j].axis.normalized();
    for (int trial = 0; trial < 400; ++trial) {
      const Joints q = random_joints(rng, model), q2 = moved(rng, model, q, trial % 3);
      const auto X = g.frames(q), X2 = g.frames(q2);
      JointAxes axes;
      axes.set(X, unit);
      for (const robot::Solid& s : g.solids()) {
        const int body = robot::body_of(s.frame);
        if (body == 0) continue;
        const auto f = static_cast<std::size_t>(s.frame);
        const Vec3 centre = s.X_LS.translation();  // in the solid's frame
        const double radius = 0.05 + 0.2 * (u(rng) + 1.0);
        const Reach r = axes.reach(X[f] * centre, radius);
        // Relative to the frame of body `from` (0: the base): only the joints after it count.
        for (int from = 0; from < body; ++from) {
          double bound = 0.0;
          for (int j = from + 1; j <= body; ++j) {
            const auto k = static_cast<std::size_t>(j - 1);
            bound += r[k] * std::abs(q2[k] - q[k]);
          }
          const auto F = static_cast<std::size_t>(from);
          for (int p = 0; p < 6; ++p) {
            const Vec3 v = Vec3(u(rng), u(rng), u(rng)).normalized() * radius;
            const Vec3 a = X[F].inverse() * (X[f] * (centre + v));
            const Vec3 b = X2[F].inverse() * (X2[f] * (centre + v));
            const double moved_by = (b - a).norm();
            ASSERT_LE(moved_by, bound + 1e-9)
                << name << ", " << s.name << " relative to frame " << from << ", trial " << trial << ": moved "
                << moved_by << " m, charged " << bound << " m";
            ++tested;
            if (moved_by > 0.9 * bound) ++tight;
          }
        }
      }
    }
  }
  EXPECT_GT(tested, 100000u);
  // The bound is no idle one: small turns of one joint move a far point nearly as much.
  EXPECT_GT(tight, tested / 50) << tight << " of " << tested << " within 10 % of the bound";
}

}  // namespace
}  // namespace mortar::execute::internal
