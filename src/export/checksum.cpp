// The canonical text of a plan and its FNV-1a checksum (written into every program header).
#include <cstdio>

#include "mortar/export/export.hpp"
#include "text.hpp"

namespace mortar::robot_program {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV offset basis (64 bit)
  for (char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;  // FNV prime (64 bit)
  }
  return h;
}

namespace {

using internal::fixed;

// Position [mm] and rotation matrix, at the precision the programs carry.
std::string pose_text(const Pose& X) {
  std::string s;
  for (int i = 0; i < 3; ++i) s += " " + fixed(X.translation()[i] * 1000.0, internal::kMmDecimals);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s += " " + fixed(X.linear()(r, c), 7);
  return s;
}

}  // namespace

std::string canonical_plan_text(const ExportInput& in) {
  const scene::RobotSetup& robot = in.robot;
  const session::Plan& plan = *in.plan;
  std::string out = "mortar-plan 1\n";
  out += "robot " + robot.model + "\n";
  out += "base" + pose_text(robot.X_WB) + "\n";
  out += "tool" + pose_text(robot.X_FT) + "\n";
  for (const auto& p : plan.layout.placements) {
    out += "placement " + p.object + " from" + pose_text(p.X_W_from) + " to" + pose_text(p.X_W_to) + "\n";
  }
  for (const auto& m : plan.motions) {
    out += "motion " + m.object + " " + plan::to_string(m.step) + (m.gripper_closed ? " closed" : " open") +
           " tcp" + pose_text(m.X_W_tcp) + " joints";
    for (double q : m.joints) out += " " + fixed(rad_to_deg(q), internal::kDegDecimals);
    out += "\n";
  }
  return out;
}

std::string plan_checksum(const ExportInput& in) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx",
                static_cast<unsigned long long>(fnv1a64(canonical_plan_text(in))));
  return buf;
}

std::string plan_checksum(const session::Session& s) { return plan_checksum(export_input(s)); }

}  // namespace mortar::robot_program
