// A robot's shape as boxes and capsules per joint frame (from its description), and its gripper.
// A test checks that frame 7 agrees with RobotModel::flange_pose() for every registered robot.
#include "mortar/robot/geometry.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

namespace mortar::robot {

namespace {

Pose translation(double x, double y, double z) {
  Pose X = Pose::Identity();
  X.translation() = Vec3(x, y, z);
  return X;
}

Solid box(std::string name, std::string part, int frame, const Vec3& centre, const Vec3& size) {
  Solid s;
  s.name = std::move(name);
  s.part = std::move(part);
  s.shape = Solid::Shape::kBox;
  s.frame = frame;
  s.X_LS = make_pose(centre);
  s.size = size;
  return s;
}

nlohmann::json vec_json(const Vec3& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

constexpr double kMinGripperTool = 0.02;  // [m] a shorter tool carries no gripper solids

}  // namespace

double GripperDescription::opening(double across, bool closed) const {
  const double half = std::max(0.0, across / 2);
  // Wider than the stroke allows: fully open, as the jaws stood before they followed the object.
  if (half + clearance > max_opening) return max_opening;
  return closed ? half : half + clearance;
}

JawFootprint jaw_footprint(const Pose& X_FT, double across, const GripperDescription& gripper) {
  const double L = X_FT.translation().z();
  if (L <= kMinGripperTool) return {};
  const double open = across > 0.0 ? gripper.opening(across, false) : gripper.max_opening;
  return {open + gripper.jaw_thickness, gripper.jaw_width / 2, L - gripper.body_share * L - RobotGeometry::kPadGap};
}

std::string to_string(Solid::Shape shape) { return shape == Solid::Shape::kBox ? "box" : "capsule"; }

RobotGeometry::RobotGeometry(const RobotDescription& robot, const Pose& X_FT, const GripperDescription& gripper)
    : model_(robot.model),
      joints_(robot.joints),
      X_6F_(robot.X_6F),
      X_FT_(X_FT),
      solids_(robot.solids),
      gripper_(gripper) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointFrame& j = joints_[i];
    origin_rotations_[i] = rpy_to_matrix(j.origin_rpy.x(), j.origin_rpy.y(), j.origin_rpy.z());
  }
  auto& s = solids_;
  // The gripper, in the flange frame (z down the approach direction): a body, then two jaws
  // that end kPadGap short of the TCP, fully open. Sized from the tool offset (0.20 m in the
  // paper's set-up). The collision checks move the jaws to the opening they have at a moment.
  const double L = X_FT.translation().z();
  if (L > kMinGripperTool) {
    const GripperDescription& gd = gripper_;
    const double body = gd.body_share * L, jaw = L - body - kPadGap;
    const double x = gd.jaw_centre(gd.max_opening);
    const Vec3 jaw_size(gd.jaw_thickness, gd.jaw_width, jaw);
    Solid b = box("gripper_body", "the gripper", kFlangeFrame, Vec3(0, 0, body / 2),
                  Vec3(gd.body_size.x(), gd.body_size.y(), body));
    Solid jl = box("jaw_left", "the gripper's jaw", kFlangeFrame, Vec3(-x, 0, body + jaw / 2), jaw_size);
    Solid jr = box("jaw_right", "the gripper's jaw", kFlangeFrame, Vec3(x, 0, body + jaw / 2), jaw_size);
    jl.jaw = jr.jaw = true;
    for (Solid* x : {&b, &jl, &jr}) {
      x->gripper = true;
      s.push_back(*x);
    }
  }
}

std::vector<Box> RobotGeometry::jaw_boxes(const Pose& X_WF, double opening) const {
  std::vector<Box> out;
  const double x = gripper_.jaw_centre(std::clamp(opening, 0.0, gripper_.max_opening));
  for (const Solid& s : solids_) {
    if (!s.jaw) continue;
    Pose X_FS = s.X_LS;
    X_FS.translation().x() = s.X_LS.translation().x() < 0.0 ? -x : x;
    out.push_back({X_WF * X_FS, s.size});
  }
  return out;
}

std::array<Pose, kFrames> RobotGeometry::frames(const Joints& q) const noexcept {
  std::array<Pose, kFrames> X{};
  X[0] = Pose::Identity();
  for (int i = 0; i < kAxes; ++i) {
    const JointFrame& j = joints_[static_cast<std::size_t>(i)];
    Pose step = translation(j.origin.x(), j.origin.y(), j.origin.z());
    step.linear() = origin_rotations_[static_cast<std::size_t>(i)] *
                    Eigen::AngleAxisd(q[static_cast<std::size_t>(i)], j.axis).toRotationMatrix();
    X[static_cast<std::size_t>(i) + 1] = X[static_cast<std::size_t>(i)] * step;
  }
  X[kFlangeFrame] = X[kAxes] * X_6F_;
  return X;
}

nlohmann::json RobotGeometry::to_json() const {
  using nlohmann::json;
  json frames = json::array();
  frames.push_back({{"name", "base"}, {"parent", nullptr}});
  for (int i = 0; i < kAxes; ++i) {
    const JointFrame& j = joints_[static_cast<std::size_t>(i)];
    frames.push_back({{"name", j.name}, {"parent", i}, {"origin_xyz", vec_json(j.origin)},
                      {"origin_rpy_deg", vec_json(j.origin_rpy * (180.0 / kPi))},
                      {"axis", vec_json(j.axis)}, {"joint", "revolute"}});
  }
  frames.push_back({{"name", "flange"}, {"parent", kAxes}, {"pose", pose_to_json(X_6F_)}, {"joint", "fixed"}});
  json solids = json::array();
  for (const Solid& s : solids_) {
    json j = {{"name", s.name}, {"part", s.part}, {"frame", s.frame}, {"shape", to_string(s.shape)},
              {"pose", pose_to_json(s.X_LS)}, {"gripper", s.gripper}, {"jaw", s.jaw}};
    if (s.shape == Solid::Shape::kBox) {
      j["size"] = vec_json(s.size);
    } else {
      j["radius"] = s.radius();
      j["length"] = s.length();
    }
    solids.push_back(std::move(j));
  }
  return {{"model", model_},
          {"frames", std::move(frames)},
          {"tool", pose_to_json(X_FT_)},
          {"pad_gap", kPadGap},
          {"gripper", {{"jaw_thickness", gripper_.jaw_thickness}, {"jaw_width", gripper_.jaw_width},
                       {"max_opening", gripper_.max_opening}, {"clearance", gripper_.clearance}}},
          {"solids", std::move(solids)},
          {"notes", "Frames 1-6 follow joints A1-A6 (controller angles); frame 7 is the flange tool0 "
                    "(z along the approach). A capsule's axis is its local z; its length excludes the caps."}};
}

}  // namespace mortar::robot
