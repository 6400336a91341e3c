#pragma once
// A robot's kinematics from its description (description.hpp): forward kinematics, closed-form
// inverse kinematics with every solution (OPW for KUKA and ABB, the UR family's solver for
// Universal Robots), joint limits, and reach checks that explain themselves. The models are in
// the registry (registry.hpp); src/robot/models/ holds their numbers and sources.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/core/pose.hpp"
#include "mortar/robot/description.hpp"

namespace mortar::robot {

// Why a pose cannot be reached, in numbers the planner turns into a sentence.
struct ReachProblem {
  enum class Kind {
    kTooFar,      // the wrist point is beyond the arm's reach
    kTooClose,    // the wrist point is inside the arm's inner dead zone
    kJointLimit,  // reachable geometrically, but every solution breaks a joint limit
  };
  Kind kind;
  double distance = 0.0;   // [m] how far beyond (kTooFar) or inside (kTooClose)
  double reach = 0.0;      // [m] the arm's reach (kTooFar) or inner radius (kTooClose)
  int axis = 0;            // 1…6 for kJointLimit: the axis the closest solution breaks
  double value = 0.0;      // [rad] that axis's value
  double limit = 0.0;      // [rad] the limit it breaks
  double range_min = 0.0;  // [rad] that axis's whole range (for the message)
  double range_max = 0.0;  // [rad]
};
std::string to_string(ReachProblem::Kind kind);
// A plain clause, e.g. "it is 0.41 m beyond the arm's 2.03 m reach".
std::string describe(const ReachProblem& problem);

class RobotModel {
 public:
  explicit RobotModel(RobotDescription description);

  const RobotDescription& description() const { return d_; }
  const std::string& name() const { return d_.model; }  // "kuka_kr60_3"
  Solver solver() const { return d_.solver; }
  const OpwParameters& opw() const { return d_.opw; }  // Solver::kOpw
  const UrParameters& ur() const { return d_.ur; }     // Solver::kUr
  const std::array<AxisLimit, kAxes>& limits() const { return d_.limits; }
  const Joints& home() const { return d_.home; }
  // Reach [m]. OPW: the horizontal distance from the axis 1 to the wrist centre with the arm
  // stretched at shoulder height (2.033 m for the KR 60-3 per the datasheet). UR: shoulder to
  // wrist 1 stretched, plus the wrist 3 length (1.30 m for the UR10e per its datasheet).
  double reach() const;

  // X_BF: the flange frame `tool0` in the robot base frame, z along the approach direction.
  Pose flange_pose(const Joints& q) const noexcept;
  // Every solution for X_BF, within the joint limits, including the ±360° variants of axes
  // whose range exceeds one turn (A4, A6). Each is confirmed by forward kinematics.
  std::vector<Joints> inverse(const Pose& X_BF) const;
  // Same, before limit filtering: used to explain why nothing is left.
  std::vector<Joints> inverse_unlimited(const Pose& X_BF) const;

  bool within_limits(const Joints& q, double tol = 0.0) const noexcept;

 private:
  RobotDescription d_;
};

// Relative weights for "closest configuration": wrist axes count less than the arm's.
double joint_distance(const Joints& a, const Joints& b);
// The solution closest to `previous` (no flip of the arm between consecutive motions).
std::optional<Joints> closest(const std::vector<Joints>& solutions, const Joints& previous);

// A robot placed in the world with a tool: base pose X_WB, tool pose X_FT (TCP in flange).
class Arm {
 public:
  Arm(const RobotModel& model, const Pose& X_WB, const Pose& X_FT)
      : model_(&model),
        X_WB_(X_WB),
        X_FT_(X_FT),
        X_BW_(X_WB.inverse(Eigen::Isometry)),
        X_TF_(X_FT.inverse(Eigen::Isometry)) {}

  const RobotModel& model() const { return *model_; }
  const Pose& base() const { return X_WB_; }
  const Pose& tool() const { return X_FT_; }

  // X_WT: TCP in the world for configuration q.
  Pose tcp_pose(const Joints& q) const noexcept;
  // The configuration closest to `previous` that puts the TCP at X_WT, or why there is none.
  Expected<Joints> solve(const Pose& X_WT, const Joints& previous) const;
  // Why X_WT cannot be reached (nullopt when it can).
  std::optional<ReachProblem> reach_problem(const Pose& X_WT) const;

 private:
  const RobotModel* model_;
  Pose X_WB_;
  Pose X_FT_;
  Pose X_BW_;  // inverses, kept for solve()
  Pose X_TF_;
};

}  // namespace mortar::robot
