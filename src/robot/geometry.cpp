// A robot's shape as boxes and capsules per joint frame (from its description), and its gripper.
// A test checks that frame 7 agrees with RobotModel::flange_pose() for every registered robot.
#include "mortar/robot/geometry.hpp"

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

// The jaws, in the flange frame: centred kJawX either side along x, each kJawThick thick and
// kJawWidth wide.
constexpr double kJawX = 0.065, kJawThick = 0.025, kJawWidth = 0.10;
constexpr double kMinGripperTool = 0.02;  // [m] a shorter tool carries no gripper solids
constexpr double kBodyShare = 0.45;       // of the tool's length, the gripper body; the jaws the rest

}  // namespace

JawFootprint jaw_footprint(const Pose& X_FT) {
  const double L = X_FT.translation().z();
  if (L <= kMinGripperTool) return {};
  return {kJawX + kJawThick / 2, kJawWidth / 2, L - kBodyShare * L - RobotGeometry::kPadGap};
}

std::string to_string(Solid::Shape shape) { return shape == Solid::Shape::kBox ? "box" : "capsule"; }

RobotGeometry::RobotGeometry(const RobotDescription& robot, const Pose& X_FT)
    : model_(robot.model), joints_(robot.joints), X_6F_(robot.X_6F), X_FT_(X_FT), solids_(robot.solids) {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const JointFrame& j = joints_[i];
    origin_rotations_[i] = rpy_to_matrix(j.origin_rpy.x(), j.origin_rpy.y(), j.origin_rpy.z());
  }
  auto& s = solids_;
  // The gripper, in the flange frame (z down the approach direction): a body, then two jaws
  // that end kPadGap short of the TCP. Sized from the tool offset (0.20 m in the paper's set-up).
  const double L = X_FT.translation().z();
  if (L > kMinGripperTool) {
    const double body = kBodyShare * L, jaw = L - body - kPadGap;
    Solid b = box("gripper_body", "the gripper", kFlangeFrame, Vec3(0, 0, body / 2), Vec3(0.18, 0.14, body));
    Solid jl = box("jaw_left", "the gripper's jaw", kFlangeFrame, Vec3(-kJawX, 0, body + jaw / 2),
                   Vec3(kJawThick, kJawWidth, jaw));
    Solid jr = box("jaw_right", "the gripper's jaw", kFlangeFrame, Vec3(kJawX, 0, body + jaw / 2),
                   Vec3(kJawThick, kJawWidth, jaw));
    jl.jaw = jr.jaw = true;
    for (Solid* x : {&b, &jl, &jr}) {
      x->gripper = true;
      s.push_back(*x);
    }
  }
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
          {"solids", std::move(solids)},
          {"notes", "Frames 1-6 follow joints A1-A6 (controller angles); frame 7 is the flange tool0 "
                    "(z along the approach). A capsule's axis is its local z; its length excludes the caps."}};
}

}  // namespace mortar::robot
