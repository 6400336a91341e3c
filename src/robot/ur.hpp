#pragma once
// Private: the closed-form kernel of the Universal Robots family (three parallel axes, no
// spherical wrist). Works in the solver's base frame (the controller's Base); see ur.cpp.
#include <array>

#include "mortar/core/pose.hpp"
#include "mortar/robot/description.hpp"

namespace mortar::robot::internal {

// Below this |sin θ5| the wrist is singular: θ6 is not determined (the family's member in the middle of the arm's reach is taken).
constexpr double kUrWristSingularSin = 1e-10;

// Up to eight solutions (shoulder left/right × wrist up/down × elbow up/down); entries
// [count, 8) are unused. Angles are not wrapped.
struct UrSolutions {
  std::array<Joints, 8> theta;
  std::array<bool, 8> singular_wrist;
  int count = 0;
  // How far the pose is from the arm's reach when there is no solution: the wrist 2 centre's
  // distance from the base axis (it must be at least |d4|) and, over the branches that got that
  // far, the shoulder-to-wrist distance nearest to the [||a2| − |a3||, |a2| + |a3|] band [m].
  double axis_distance = 0.0;
  double planar_distance = -1.0;  // < 0: no branch got that far
};

// tool0 in the solver's base frame for joint angles q.
Pose ur_forward(const UrParameters& p, const Joints& q) noexcept;

// Every solution for X_SF (tool0 in the solver's base frame), each confirmed by forward
// kinematics to 1e-8 m and 1e-8 rad.
void ur_inverse(const UrParameters& p, const Pose& X_SF, UrSolutions& out) noexcept;

}  // namespace mortar::robot::internal
