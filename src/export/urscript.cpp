// Universal Robots conventions (rotation vectors) and the reader of the URScript subset this
// module writes.
#include "mortar/export/urscript.hpp"

#include <cmath>
#include <regex>
#include <sstream>

#include "text.hpp"

namespace mortar::robot_program {

Vec3 rotation_vector(const Mat3& R, const Vec3& hint) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // angle in [0, π]
  const double s = q.vec().norm();
  if (s < 1e-15) return Vec3::Zero();
  const double angle = 2.0 * std::atan2(s, q.w());
  Vec3 axis = q.vec() / s;
  // At 180° the axis and its opposite are the same turn: keep the side of the previous vector, so
  // that poses of a tool pointing down (half a turn about a level axis) do not alternate.
  if (angle > kPi - 1e-6 && axis.dot(hint) < 0.0) axis = -axis;
  return axis * angle;
}

Mat3 from_rotation_vector(const Vec3& r) {
  const double angle = r.norm();
  if (angle < 1e-15) return Mat3::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

namespace {

using internal::numbers_in;

Error bad(std::size_t line, const std::string& what) {
  return Error(ErrorCode::kBadInput, "URScript line " + std::to_string(line) + ": " + what);
}


Pose pose_of(const std::vector<double>& v) {
  return make_pose(Vec3(v[0], v[1], v[2]), from_rotation_vector(Vec3(v[3], v[4], v[5])));
}

}  // namespace

Expected<UrProgram> read_urscript(const std::string& text) {
  UrProgram p;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  const std::regex def(R"(^def\s+(\w+)\(\):)");
  const std::regex tcp(R"(^\s*set_tcp\(p\[([^\]]*)\]\))");
  const std::regex payload(R"(^\s*set_payload\(([-0-9.eE+]+))");
  const std::regex movej(R"(^\s*movej\(\[([^\]]*)\])");
  const std::regex movel(R"(^\s*movel\(p\[([^\]]*)\])");
  const std::regex out(R"(^\s*set_digital_out\(\d+,\s*(True|False)\))");
  const std::regex checksum(R"(checksum (fnv1a64:[0-9a-f]{16}))");
  std::smatch m;
  while (std::getline(in, line)) {
    ++n;
    if (std::regex_search(line, m, checksum) && p.checksum.empty()) p.checksum = m[1];
    const std::string code = line.substr(0, line.find('#'));
    if (std::regex_search(code, m, def)) {
      p.name = m[1];
    } else if (std::regex_search(code, m, tcp)) {
      const auto v = numbers_in(m[1]);
      if (v.size() != 6) return bad(n, "set_tcp needs 6 numbers");
      p.tcp = pose_of(v);
    } else if (std::regex_search(code, m, payload)) {
      p.payload = std::strtod(m[1].str().c_str(), nullptr);
    } else if (std::regex_search(code, m, movej)) {
      const auto v = numbers_in(m[1]);
      if (v.size() != 6) return bad(n, "movej needs 6 joint values");
      UrMove mv;
      mv.kind = "movej";
      mv.joint_target = true;
      for (int i = 0; i < robot::kAxes; ++i) mv.joints[static_cast<std::size_t>(i)] = v[static_cast<std::size_t>(i)];
      p.moves.push_back(mv);
    } else if (std::regex_search(code, m, movel)) {
      const auto v = numbers_in(m[1]);
      if (v.size() != 6) return bad(n, "movel needs a pose of 6 numbers");
      UrMove mv;
      mv.kind = "movel";
      mv.pose = pose_of(v);
      p.moves.push_back(mv);
    } else if (std::regex_search(code, m, out)) {
      p.gripper.push_back(m[1] == "True");
    }
  }
  if (p.name.empty()) return bad(n, "no def");
  return p;
}

}  // namespace mortar::robot_program
