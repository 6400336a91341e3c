#pragma once
// Private: near time-optimal timing of a joint path that starts and ends at rest.
//
// The path is the spline through its knots (cubic Hermite, tangents by three-point differences
// in the chord-length parameter s, so a straight joint-space line stays exactly straight). Its
// timing is the path parameterisation by reachability: on the grid of the knots, a backward pass
// finds the largest ṡ² from which the arm can still stop at the end, a forward pass accelerates
// as hard as every axis allows under it; between knots s̈ is constant. The result is then
// evaluated at points inside every interval against the true limits and slowed where it exceeds
// them, so the limits hold everywhere, not only at the knots.
#include <array>
#include <vector>

#include "mortar/core/pose.hpp"
#include "mortar/execute/trajectory.hpp"

namespace mortar::execute::internal {

struct AxisLimits {
  std::array<double, robot::kAxes> speed{};         // [rad/s]
  std::array<double, robot::kAxes> acceleration{};  // [rad/s²]
};

// The limits of `model` times `fraction`.
AxisLimits scaled_limits(const robot::RobotModel& model, double fraction);

// A TCP speed cap on part of the path: knots [first, last] at most `speed` [m/s].
struct TcpCap {
  std::size_t first = 0, last = 0;
  double speed = 0.0;
};

// Times the path through `knots` (at least two, consecutive knots distinct) from rest at t0 to
// rest. `tcp`: the TCP position at each knot (needed only with caps). The run's knots are these
// and, where two are far apart, more on the spline between them; `kept` receives where each of
// the given knots is among them. `incremental`: each repair round recomputes the passes only
// where its new caps can change them (the same values to the bit); false recomputes them whole
// every round, the reference the tests hold the shortcut to.
Run time_run(std::vector<robot::Joints> knots, const AxisLimits& limits, double t0,
             const std::vector<Vec3>& tcp = {}, const std::vector<TcpCap>& caps = {},
             std::vector<std::size_t>* kept = nullptr, bool incremental = true);

// Position (and velocity, acceleration) of a run at time t (clamped to its span).
robot::Joints run_at(const Run& run, double t, robot::Joints* velocity = nullptr, robot::Joints* acceleration = nullptr);

// The path's spline at s, with dq/ds and d²q/ds² (interval k: s_k ≤ s ≤ s_{k+1}).
robot::Joints run_spline(const Run& run, std::size_t k, double s, robot::Joints* d1 = nullptr, robot::Joints* d2 = nullptr);

}  // namespace mortar::execute::internal
