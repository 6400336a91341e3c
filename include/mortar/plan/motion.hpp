#pragma once
// The paper's six-motion pick-and-place cycle (its Table 1) for every placement, each with the
// robot configuration that reaches it.
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/robot/kinematics.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::plan {

enum class Step { kApproach, kDescend, kGrasp, kLift, kTransfer, kRelease };
std::string to_string(Step s);
inline constexpr int kStepsPerCycle = 6;

struct Motion {
  std::string object;
  Step step = Step::kApproach;
  bool gripper_closed = false;
  Pose X_W_tcp = Pose::Identity();
  robot::Joints joints{};  // controller angles A1…A6 [rad]
};

struct MotionSettings {
  double clearance = 0.15;  // [m] approach and lift height above the grasp
};

// Expands every placement into its cycle and solves IK for each motion, each configuration
// the closest to the one before (starting at the robot's home). Fails with a sentence naming the
// object and the step when a pose cannot be reached.
Expected<std::vector<Motion>> plan_motions(const Layout& layout, const scene::Scene& scene,
                                           const robot::Arm& arm,
                                           const MotionSettings& settings = {});

// The robot the scene names, in the scene's set-up.
robot::Arm make_arm(const scene::Scene& scene);

}  // namespace mortar::plan
