#pragma once
// Helpers shared by the robot tests: seeded sampling within limits and joint comparisons.
#include <cmath>
#include <random>
#include <string>

#include "../support/property.hpp"
#include "mortar/robot/kinematics.hpp"

namespace mortar::robot::testing {

using mortar::testing::property_samples;  // MORTAR_PROPERTY_SAMPLES, tests/support/property.hpp
using mortar::testing::property_seed;     // MORTAR_SEED
using mortar::testing::trace;

// Uniform joints within the limits shrunk by `margin` [rad]; |A5| kept ≥ `min_a5` [rad].
inline Joints random_joints(std::mt19937_64& rng, const RobotModel& model, double margin,
                            double min_a5) {
  Joints q{};
  for (int i = 0; i < kAxes; ++i) {
    const auto& lim = model.limits()[i];
    std::uniform_real_distribution<double> u(lim.min + margin, lim.max - margin);
    q[i] = u(rng);
  }
  if (std::abs(q[4]) < min_a5) q[4] = std::copysign(min_a5, q[4] == 0.0 ? 1.0 : q[4]);
  return q;
}

// True near the stretched elbow of an OPW arm (A3 ≈ 10.03° for the KR 60-3), where the elbow-up
// and elbow-down solutions nearly coincide and a perturbed seed may pick either.
inline bool near_stretched_elbow(const RobotModel& model, const Joints& q, double margin) {
  const OpwParameters& p = model.opw();
  const double stretched = (-std::atan2(p.a2, p.c3) + p.offsets[2]) * p.signs[2];  // controller angle
  return std::abs(wrap_angle(q[2] - stretched)) < margin;
}

inline double max_abs_diff(const Joints& a, const Joints& b) {
  double d = 0.0;
  for (int i = 0; i < kAxes; ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

inline bool contains(const std::vector<Joints>& sols, const Joints& q, double tol) {
  for (const Joints& s : sols)
    if (max_abs_diff(s, q) < tol) return true;
  return false;
}

inline Joints deg(double a1, double a2, double a3, double a4, double a5, double a6) {
  return {deg_to_rad(a1), deg_to_rad(a2), deg_to_rad(a3),
          deg_to_rad(a4), deg_to_rad(a5), deg_to_rad(a6)};
}

}  // namespace mortar::robot::testing
