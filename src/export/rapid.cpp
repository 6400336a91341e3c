// ABB conventions (quaternions, confdata) and the reader of the RAPID subset this module writes.
#include "mortar/export/rapid.hpp"

#include <cmath>
#include <regex>
#include <sstream>

#include "mortar/robot/geometry.hpp"
#include "text.hpp"

namespace mortar::robot_program {

namespace {
int quarter(double rad) { return static_cast<int>(std::floor(rad_to_deg(rad) / 90.0 + 1e-9)); }
}  // namespace

RapidConf rapid_conf(const robot::RobotModel& model, const robot::Joints& q) {
  const robot::RobotDescription& d = model.description();
  const auto X = robot::RobotGeometry(d, Pose::Identity()).frames(q);
  const Pose X_BF = model.flange_pose(q);
  const Vec3 W = X_BF.translation() - d.opw.c4 * X_BF.linear().col(2);  // wrist centre
  const bool behind_axis1 = (W - X[1].translation()).dot(X[1].linear().col(0)) < 0.0;
  const Vec3 lower_arm = X[3].translation() - X[2].translation();
  const Vec3 axis2 = X[2].linear() * d.joints[1].axis;
  const bool behind_lower_arm = lower_arm.cross(W - X[2].translation()).dot(axis2) < 0.0;
  RapidConf c;
  c.cf1 = quarter(q[0]);
  c.cf4 = quarter(q[3]);
  c.cf6 = quarter(q[5]);
  c.cfx = (behind_axis1 ? 4 : 0) + (behind_lower_arm ? 2 : 0) + (q[4] < 0.0 ? 1 : 0);
  return c;
}

namespace {

using internal::numbers_in;

Error bad(std::size_t line, const std::string& what) {
  return Error(ErrorCode::kBadInput, "RAPID line " + std::to_string(line) + ": " + what);
}


Pose pose_of(const std::vector<double>& v, std::size_t at) {
  Eigen::Quaterniond q(v[at + 3], v[at + 4], v[at + 5], v[at + 6]);
  q.normalize();
  return make_pose(Vec3(v[at], v[at + 1], v[at + 2]) / 1000.0, q.toRotationMatrix());
}

}  // namespace

Expected<RapidProgram> read_rapid(const std::string& text) {
  RapidProgram p;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  const std::regex module(R"(^\s*MODULE\s+(\w+))");
  const std::regex data(R"(^\s*(?:TASK\s+)?(CONST|PERS)\s+(robtarget|jointtarget|tooldata|wobjdata)\s+(\w+)\s*:=\s*(.*);\s*$)");
  const std::regex move(R"(^\s*(MoveAbsJ|MoveJ|MoveL)\s+(\w+)\s*,\s*\w+\s*,\s*(\w+)\s*,\s*\w+.*;)");
  const std::regex setdo(R"(^\s*SetDO\s+\w+\s*,\s*([01])\s*;)");
  const std::regex checksum(R"(checksum (fnv1a64:[0-9a-f]{16}))");
  std::smatch m;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (std::regex_search(line, m, checksum) && p.checksum.empty()) p.checksum = m[1];
    const std::string code = line.substr(0, line.find('!'));
    if (std::regex_search(code, m, module)) {
      p.module = m[1];
    } else if (std::regex_match(code, m, data)) {
      const std::string type = m[2], name = m[3];
      const std::vector<double> v = numbers_in(m[4]);
      if (type == "robtarget") {
        if (v.size() < 11) return bad(n, "robtarget " + name + " has " + std::to_string(v.size()) + " numbers");
        RapidTarget t;
        t.name = name;
        t.pose = pose_of(v, 0);
        t.conf = {static_cast<int>(v[7]), static_cast<int>(v[8]), static_cast<int>(v[9]), static_cast<int>(v[10])};
        p.targets[name] = t;
      } else if (type == "jointtarget") {
        if (v.size() < 6) return bad(n, "jointtarget " + name + " has " + std::to_string(v.size()) + " numbers");
        RapidTarget t;
        t.name = name;
        t.joint = true;
        for (int i = 0; i < robot::kAxes; ++i) t.joints[static_cast<std::size_t>(i)] = deg_to_rad(v[static_cast<std::size_t>(i)]);
        p.targets[name] = t;
      } else if (type == "tooldata") {
        // [robhold, [[x,y,z],[q]], [mass, [cog], [aom], ix, iy, iz]]: robhold is TRUE, not a number.
        if (v.size() < 7) return bad(n, "tooldata " + name + " has " + std::to_string(v.size()) + " numbers");
        p.tool = pose_of(v, 0);
      } else if (type == "wobjdata") {
        // [robhold, ufprog, ufmec, uframe, oframe]: the first three are not numbers.
        if (v.size() < 7) return bad(n, "wobjdata " + name + " has " + std::to_string(v.size()) + " numbers");
        p.wobj = pose_of(v, 0);
      }
    } else if (std::regex_search(code, m, move)) {
      p.moves.push_back({m[1], m[2], m[3]});
      if (!p.targets.count(m[2])) return bad(n, m[1].str() + " to " + m[2].str() + ", which is not declared above");
    } else if (std::regex_search(code, m, setdo)) {
      p.gripper.push_back(m[1] == "1");
    }
  }
  if (p.module.empty()) return bad(n, "no MODULE");
  return p;
}

}  // namespace mortar::robot_program
