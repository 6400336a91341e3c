#pragma once
// The universal checks of a plan, independent of the planner's own: FK of every motion equals
// its TCP, joints within limits, six motions per placement, no overlaps in the final
// arrangement. Shared by the property tests of the planner and of the interpreter.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mortar/plan/motion.hpp"
#include "mortar/session/session.hpp"

namespace mortar::testing {

// Independent of the planner's own checks: FK, limits, the cycle's shape, and no overlaps in
// the final arrangement.
inline void expect_plan_is_sound(const session::Session& s, const std::string& where) {
  const auto arm = plan::make_arm(s.scene());
  const auto& pl = s.plan();
  ASSERT_EQ(pl.motions.size(), 6 * pl.layout.placements.size()) << where;
  for (const auto& m : pl.motions) {
    ASSERT_TRUE(arm.model().within_limits(m.joints)) << where << " " << m.object;
    const Pose fk = arm.tcp_pose(m.joints);
    ASSERT_LT(position_error(fk, m.X_W_tcp), 1e-4) << where << " " << m.object << " " << plan::to_string(m.step);
    ASSERT_LT(rotation_error(fk, m.X_W_tcp), 1e-4) << where;
  }
  std::vector<Box> final_boxes;
  std::vector<std::string> names;
  for (const auto& o : s.scene().objects()) {
    Pose X = o.X_WO;
    for (const auto& p : pl.layout.placements) {
      if (p.object == o.name) X = p.X_W_to;
    }
    final_boxes.push_back(o.box_at(X));
    names.push_back(o.name);
  }
  for (std::size_t i = 0; i < final_boxes.size(); ++i) {
    for (std::size_t k = i + 1; k < final_boxes.size(); ++k) {
      ASSERT_FALSE(boxes_overlap(final_boxes[i], final_boxes[k], 0.001)) << where << ": " << names[i] << " / " << names[k];
    }
  }
}

}  // namespace mortar::testing
