#pragma once
// Private: how far turning the joints can move a body, from where the joints' axes are now.
#include <array>

#include "mortar/core/pose.hpp"
#include "mortar/robot/geometry.hpp"

namespace mortar::execute::internal {

// Per joint, a distance [m]: a point moves by at most Σ_j reach_j·|Δq_j|.
using Reach = std::array<double, robot::kAxes>;

// The joints' axes at one configuration, in the robot's base frame.
class JointAxes {
 public:
  // From the frames at q (RobotGeometry::frames) and each joint's unit axis in its own frame.
  void set(const std::array<Pose, robot::kFrames>& X_BL, const std::array<Vec3, robot::kAxes>& unit_axes) {
    for (std::size_t j = 0; j < along_.size(); ++j) {
      along_[j] = X_BL[j + 1].linear() * unit_axes[j];
      through_[j] = X_BL[j + 1].translation();
    }
  }
  // The reach from each axis of a sphere (centre in the base frame) carried by the joints.
  // Turning the joints from q to any q' one at a time, A1 first, joint j turns while the joints
  // after it still stand as at q, so the sphere's points keep their distances from axis j as at
  // q and move by at most that distance times |Δq_j|: the centre's distance plus the radius.
  // The same holds for the motion relative to any frame before the joints counted.
  Reach reach(const Vec3& centre_B, double radius) const {
    Reach r{};
    for (std::size_t j = 0; j < r.size(); ++j) {
      const Vec3 d = centre_B - through_[j];
      r[j] = (d - along_[j] * d.dot(along_[j])).norm() + radius;
    }
    return r;
  }

 private:
  std::array<Vec3, robot::kAxes> along_{}, through_{};
};

}  // namespace mortar::execute::internal
