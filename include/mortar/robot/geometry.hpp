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

#include "mortar/core/box.hpp"
#include "mortar/core/pose.hpp"
#include "mortar/robot/description.hpp"

namespace mortar::robot {

inline constexpr int kBaseFrame = 0;
inline constexpr int kFlangeFrame = 7;
inline constexpr int kFrames = 8;

// The parallel gripper on the flange, as data: two jaws that close along the flange's x axis
// (the grasp axis), each `jaw_thickness` thick along it and `jaw_width` wide across it. A jaw's
// opening is the distance of its inner face from the TCP axis (half the gap between the jaws):
// it comes down open by `clearance` beyond the object's half-width across the grasp axis, closes
// on the object to carry it, and opens by `clearance` again to release it, never beyond
// `max_opening`. An object wider than the gripper opens is met with the jaws fully open, as
// before this model (the paper's bricks and beams: the jaws stay above their top face).
struct GripperDescription {
  double jaw_thickness = 0.025;  // [m] along the grasp axis
  double jaw_width = 0.10;       // [m] across it
  double max_opening = 0.0525;   // [m] the inner faces' farthest distance from the TCP axis
  double clearance = 0.01;       // [m] beyond the object's side while the jaws are open
  double body_share = 0.45;      // of the tool's length, the gripper body; the jaws the rest
  Vec3 body_size = Vec3(0.18, 0.14, 0.0);  // [m] the body's x and y (z from the tool's length)

  // The jaws' opening for an object `across` wide along the grasp axis [m]: open to approach or
  // release it, or closed on it (`closed`) to carry it.
  double opening(double across, bool closed) const;
  // The jaw's centre on the flange's x axis at opening `opening` [m].
  double jaw_centre(double opening) const { return opening + jaw_thickness / 2; }
};

class RobotGeometry {
 public:
  // The described arm with a gripper whose TCP is X_FT (the scene's `robot.tool`): its body and
  // jaws fill the space between the flange and the TCP, ending kPadGap short of it.
  RobotGeometry(const RobotDescription& robot, const Pose& X_FT, const GripperDescription& gripper = {});

  const std::string& model() const { return model_; }
  const std::array<JointFrame, kAxes>& joints() const { return joints_; }
  const Pose& X_6F() const { return X_6F_; }   // flange `tool0` in frame 6
  const Pose& X_FT() const { return X_FT_; }   // TCP in the flange frame
  const std::vector<Solid>& solids() const { return solids_; }
  // The gripper its jaw solids follow; they stand fully open (max_opening) in solids().
  const GripperDescription& gripper() const { return gripper_; }
  // The jaws' solids as boxes in the world at `opening`, the flange at X_WF (none without a
  // gripper): what the collision checks test at that opening.
  std::vector<Box> jaw_boxes(const Pose& X_WF, double opening) const;
  // The same with the TCP at X_WT.
  std::vector<Box> jaw_boxes_at_tcp(const Pose& X_WT, double opening) const {
    return jaw_boxes(X_WT * X_FT_.inverse(Eigen::Isometry), opening);
  }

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
  GripperDescription gripper_;
  // Each joint's fixed origin rotation (from its URDF RPY), computed once at construction; the
  // same product as before per call, so frames() gives the same poses to the last bit (the
  // physics check's outcome depends on them).
  std::array<Mat3, kAxes> origin_rotations_{};
};

std::string to_string(Solid::Shape shape);

// Half the footprint, seen from above along the TCP's x and y, of the gripper's jaws that come
// down to the TCP (zero when the tool is too short to carry a gripper), open for an object
// `across` wide along the grasp axis (fully open when across is 0): an object narrower than that
// has the jaws hanging over its sides, so a taller neighbour must keep clear of them [m].
struct JawFootprint {
  double half_x = 0.0, half_y = 0.0;
  double length = 0.0;  // how far up from the TCP the jaws reach
};
JawFootprint jaw_footprint(const Pose& X_FT, double across = 0.0, const GripperDescription& gripper = {});

}  // namespace mortar::robot
