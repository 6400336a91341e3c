#pragma once
// The Universal Robots side of the export: rotation vectors and the controller's Base frame as
// URScript uses them, and a small reader for the URScript this module writes.
//
// Conventions (URScript): lengths in metres, angles in radians; a pose p[x, y, z, rx, ry, rz]
// is a position and a rotation vector (axis × angle, angle in [0, π]) in the controller's Base
// frame, which is the robot description's solver frame (X_B_solver: the URDF base_link turned
// 180° about z on UR arms).
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/core/pose.hpp"
#include "mortar/robot/kinematics.hpp"

namespace mortar::robot_program {

// The rotation vector of R (angle in [0, π]). Near π the axis is taken from R's symmetric part
// and its sign chosen toward `hint` (the previous vector), so consecutive poses do not flip.
Vec3 rotation_vector(const Mat3& R, const Vec3& hint = Vec3::Zero());
Mat3 from_rotation_vector(const Vec3& r);

struct UrMove {
  std::string kind;       // "movej" or "movel"
  bool joint_target = false;    // movej to joint values (else a pose)
  robot::Joints joints{};       // [rad]
  Pose pose = Pose::Identity(); // movel: TCP in the controller's Base frame [m]
};
struct UrProgram {
  std::string name;                 // def name
  std::vector<UrMove> moves;
  std::vector<bool> gripper;        // every set_digital_out in order: true = closed
  std::optional<Pose> tcp;          // set_tcp
  std::optional<double> payload;    // set_payload [kg]
  std::string checksum;
};
// Reads the URScript subset this module writes. Fails with kBadInput naming the line.
Expected<UrProgram> read_urscript(const std::string& text);

}  // namespace mortar::robot_program
