#pragma once
// The ABB side of the export: quaternions and confdata as RAPID writes them, and a small reader
// for the RAPID this module writes (for round-trip tests and checks).
//
// Conventions (ABB RAPID):
// - A pose is [[x, y, z], [q1, q2, q3, q4]]: position [mm], orientation as a unit quaternion with
//   the real part first (q1 = w), q1 ≥ 0 here.
// - confdata [cf1, cf4, cf6, cfx]: cf1, cf4, cf6 the quarter turn axis 1, 4, 6 stands in
//   (floor(angle / 90°): 0…3 for 0…360°, −1…−4 below 0); cfx the arm's configuration, as the
//   RAPID reference describes it for six-axis arms: 4 when the wrist centre is behind axis 1,
//   + 2 when it is behind the lower arm, + 1 when axis 5 is negative.
// - Robtargets are TCP poses in the work object wobjMortar, the scene's world frame seen from
//   the robot base; the tool is the scene's TCP in ABB's tool0 (the flange, z out of it).
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/core/pose.hpp"
#include "mortar/robot/kinematics.hpp"

namespace mortar::robot_program {

struct RapidConf {
  int cf1 = 0, cf4 = 0, cf6 = 0, cfx = 0;
  bool operator==(const RapidConf&) const = default;
};
RapidConf rapid_conf(const robot::RobotModel& model, const robot::Joints& q);

// What the reader recovers from a module.
struct RapidTarget {
  std::string name;
  bool joint = false;       // jointtarget (joints) rather than robtarget (a pose)
  Pose pose = Pose::Identity();  // robtarget: TCP in the work object [m]
  RapidConf conf;           // robtarget
  robot::Joints joints{};   // jointtarget [rad]
};
struct RapidMove {
  std::string kind;   // "MoveAbsJ", "MoveJ" or "MoveL"
  std::string target;
  std::string zone;   // "fine", "zMortar"
};
struct RapidProgram {
  std::string module;
  std::map<std::string, RapidTarget> targets;
  std::vector<RapidMove> moves;
  std::vector<bool> gripper;           // every SetDO in order: true = closed
  std::optional<Pose> tool, wobj;      // tooldata tframe, wobjdata uframe [m]
  std::string checksum;
};
// Reads the RAPID subset this module writes. Fails with kBadInput naming the line.
Expected<RapidProgram> read_rapid(const std::string& text);

}  // namespace mortar::robot_program
