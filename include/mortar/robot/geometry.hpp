#pragma once
// The robot's shape: its description's links as simple solids (boxes and capsules) in its joint
// frames, plus the gripper on the flange. This is the ONE model of the robot's geometry: the
// collision checks (mortar::execute), the physics model (mortar::sim) and the browser's 3D
// preview (to_json()) all read it, so they can never disagree about where the arm is.
//
// Frames: 0 is the robot base; frame i (1…6) is the child frame of joint i, following the
// description's URDF joint chain (controller angle = joint angle); frame 7 is the flange frame
// `tool0` (z along the approach direction), as RobotModel::flange_pose() returns it. The
// gripper's solids live in frame 7.
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "mortar/core/pose.hpp"
#include "mortar/robot/description.hpp"

namespace mortar::robot {

inline constexpr int kBaseFrame = 0;
inline constexpr int kFlangeFrame = 7;
inline constexpr int kFrames = 8;

class RobotGeometry {
 public:
  // The described arm with a gripper whose TCP is X_FT (the scene's `robot.tool`): its body and
  // jaws fill the space between the flange and the TCP, ending kPadGap short of it.
  RobotGeometry(const RobotDescription& robot, const Pose& X_FT);

  const std::string& model() const { return model_; }
  const std::array<JointFrame, kAxes>& joints() const { return joints_; }
  const Pose& X_6F() const { return X_6F_; }   // flange `tool0` in frame 6
  const Pose& X_FT() const { return X_FT_; }   // TCP in the flange frame
  const std::vector<Solid>& solids() const { return solids_; }

  // Poses X_BLi of frames 0…7 in the robot base frame for controller angles q.
  std::array<Pose, kFrames> frames(const Joints& q) const noexcept;

  // {"model", "frames": [...], "tool", "solids": [...]} (lengths in metres, angles in degrees;
  // a revolute frame has origin_xyz, origin_rpy_deg and axis).
  nlohmann::json to_json() const;

  // The gap left between the jaws' pads and the TCP plane, so that a gripper resting on an
  // object's top face never counts as touching it or its neighbours [m].
  static constexpr double kPadGap = 0.002;

 private:
  std::string model_;
  std::array<JointFrame, kAxes> joints_{};
  Pose X_6F_ = Pose::Identity();
  Pose X_FT_ = Pose::Identity();
  std::vector<Solid> solids_;
  // Each joint's fixed origin rotation (from its URDF RPY), computed once at construction; the
  // same product as before per call, so frames() gives the same poses to the last bit (the
  // physics check's outcome depends on them).
  std::array<Mat3, kAxes> origin_rotations_{};
};

std::string to_string(Solid::Shape shape);

// Half the footprint, seen from above along the TCP's x and y, of the gripper's jaws that come
// down to the TCP (zero when the tool is too short to carry a gripper): an object narrower than
// that has the jaws hanging over its sides, so a taller neighbour must keep clear of them [m].
struct JawFootprint {
  double half_x = 0.0, half_y = 0.0;
  double length = 0.0;  // how far up from the TCP the jaws reach
};
JawFootprint jaw_footprint(const Pose& X_FT);

}  // namespace mortar::robot
