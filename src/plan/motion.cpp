#include "mortar/plan/motion.hpp"

#include "mortar/robot/geometry.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <cmath>
#include <utility>

namespace mortar::plan {

std::string to_string(Step s) {
  switch (s) {
    case Step::kApproach: return "approach";
    case Step::kDescend: return "descend";
    case Step::kGrasp: return "grasp";
    case Step::kLift: return "lift";
    case Step::kTransfer: return "transfer";
    case Step::kRelease: return "release";
  }
  return "approach";
}

robot::Arm make_arm(const scene::Scene& scene) {
  return robot::Arm(scene.robot_model(), scene.robot().X_WB, scene.robot().X_FT);
}

namespace {

// The six TCP poses of one cycle. The gripper meets the object's top face at its centre,
// pointing straight down, its x axis along the object's x (or turned half a turn: a box is
// the same box turned 180°, and that choice can spare the wrist a long twist).
// `quarter`: the grip turned a quarter turn about the object's vertical, the jaws across its y
// (the object still ends as the plan says: only the gripper's angle about it changes).
std::array<Pose, kStepsPerCycle> cycle_poses(const Placement& p, const scene::Object& o,
                                             double clearance, bool flip, bool quarter) {
  const Box from = o.box_at(p.X_W_from);
  const Box to = o.box_at(p.X_W_to);
  const double heading = yaw_of(p.X_W_from.linear()) + (flip ? kPi : 0.0) + (quarter ? kPi / 2 : 0.0);
  const Mat3 R_grasp = rot_z(heading) * Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();
  // The object turns rigidly with the gripper: R_release = (R_to · R_fromᵀ) · R_grasp.
  const Mat3 R_release = p.X_W_to.linear() * p.X_W_from.linear().transpose() * R_grasp;
  const Vec3 grasp(from.centre().x(), from.centre().y(), from.top_z());
  const Vec3 place(to.centre().x(), to.centre().y(), to.top_z());
  const Vec3 up = Vec3::UnitZ() * clearance;
  return {make_pose(grasp + up, R_grasp), make_pose(grasp, R_grasp), make_pose(grasp, R_grasp),
          make_pose(grasp + up, R_grasp), make_pose(place, R_release), make_pose(place, R_release)};
}

// Whether the jaws, open for the object held as the grasp pose X_WT holds it, would cut into
// any object but `self` where `boxes` stand, at the TCP pose X_WT (the collision checks decide;
// this only chooses the grip that spares the neighbours).
bool jaws_hit(const robot::RobotGeometry& g, const Pose& X_W_grasp, const Pose& X_WT, const Placement& p,
              const scene::Object& o, const std::vector<Box>& boxes, std::size_t self) {
  const Vec3 a = p.X_W_from.linear().transpose() * X_W_grasp.linear().col(0);
  const double opening = g.gripper().opening(a.cwiseAbs().dot(o.size), false);
  constexpr double kTouch = 0.0005;  // [m] as the checks' shrink of the objects
  for (const Box& jaw : g.jaw_boxes_at_tcp(X_WT, opening)) {
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      if (k != self && boxes_overlap(jaw, boxes[k], kTouch)) return true;
    }
  }
  return false;
}

constexpr std::array<bool, kStepsPerCycle> kClosed = {false, false, true, true, true, false};

std::string plural_word(const std::string& w) {
  if (w.empty()) return "objects";
  const char last = w.back();
  return w + (last == 's' || last == 'x' || last == 'h' ? "es" : "s");
}

std::string where(Step s, const Placement& p, const scene::Scene& scene, const std::string& target) {
  const bool at_pick = s == Step::kApproach || s == Step::kDescend || s == Step::kGrasp || s == Step::kLift;
  if (at_pick) {
    const std::string& on = scene.support_of(p.object);
    return "pick up " + p.object + (on.empty() ? "" : " from " + on);
  }
  return "put " + p.object + " down" + (target.empty() ? "" : " on " + target);
}

// When a structure's upper objects cannot be put down, say so in the user's terms first: the
// structure, how high it would stand, how much of it the robot reaches, and the way out.
std::string too_high_first(const Layout& layout, std::size_t failing, const scene::Scene& scene,
                           const std::string& detail) {
  const Placement& p = layout.placements[failing];
  const TaskInfo& task = layout.tasks[static_cast<std::size_t>(p.task)];
  const scene::Object* table = scene.find(task.target);
  const scene::Object* o = scene.find(p.object);
  if (!table || !o || (task.op != "STACK" && task.op != "WALL")) return detail;
  const double top = table->box().top_z();
  const double bottom = o->box_at(p.X_W_to).bottom_z() - top;
  if (bottom < 0.5 * o->size.z()) return detail;  // the first level already fails: not a height
  double height = 0.0;
  std::vector<double> levels;  // bottoms of the levels below the one that fails
  for (const auto& q : layout.placements) {
    if (q.task != p.task) continue;
    const Box b = scene.find(q.object)->box_at(q.X_W_to);
    height = std::max(height, b.top_z() - top);
    const double z = b.bottom_z() - top;
    if (z < bottom - 1e-4 && std::none_of(levels.begin(), levels.end(), [&](double l) { return std::abs(l - z) < 1e-4; })) {
      levels.push_back(z);
    }
  }
  const int ok = static_cast<int>(levels.size());
  const bool wall = task.op == "WALL";
  const std::string unit = wall ? (ok == 1 ? "course" : "courses") : o->type + (ok == 1 ? "" : "s");
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f m", height);
  const std::string height_text(buf);
  std::snprintf(buf, sizeof buf, "%.2f m", bottom);
  const std::string what = task.summary.empty() ? std::string(wall ? "The wall" : "The stack")
                                                : std::string(1, static_cast<char>(std::toupper(task.summary[0]))) + task.summary.substr(1);
  return what + " would stand " + height_text + " high, but the robot can put " + plural_word(o->type) +
         " down on " + task.target + " only below " + buf + " above it (" + std::to_string(ok) + " " + unit +
         "). Ask for at most " + std::to_string(ok) + " " + unit + ", or build it lower. (" + detail + ")";
}

}  // namespace

Expected<std::vector<Motion>> plan_motions(const Layout& layout, const scene::Scene& scene,
                                           const robot::Arm& arm, const MotionSettings& settings) {
  std::vector<Motion> out;
  out.reserve(layout.placements.size() * kStepsPerCycle);
  robot::Joints prev = arm.model().home();
  const robot::RobotGeometry geometry(scene.robot_model().description(), scene.robot().X_FT, scene.robot().gripper);
  std::vector<Box> boxes;  // every object where it stands as the cycles run
  for (const auto& o : scene.objects()) boxes.push_back(o.box());
  for (const Placement& p : layout.placements) {
    const scene::Object* o = scene.find(p.object);
    if (!o) return Error(ErrorCode::kInternal, "The plan names " + p.object + ", which is not in the scene.");
    const auto self = static_cast<std::size_t>(scene.index_of(p.object));
    // Try both equivalent grips; keep the one that moves the joints least. Where its jaws would
    // hit a neighbour at the pick or the set-down, try the grip a quarter turn round as well.
    std::array<Motion, kStepsPerCycle> best{};
    double best_cost = INFINITY;
    bool best_hits = false;
    std::optional<Error> failure;
    for (bool quarter : {false, true}) {
      if (quarter && std::isfinite(best_cost) && !best_hits) break;
      std::array<Motion, kStepsPerCycle> turn_best{};
      double turn_cost = INFINITY;
      bool turn_hits = false;
      for (bool flip : {false, true}) {
        const auto poses = cycle_poses(p, *o, settings.clearance, flip, quarter);
        std::array<Motion, kStepsPerCycle> cyc{};
        robot::Joints q = prev;
        double cost = 0;
        bool ok = true;
        for (int k = 0; k < kStepsPerCycle && ok; ++k) {
          auto sol = arm.solve(poses[static_cast<std::size_t>(k)], q);
          if (!sol) {
            ok = false;
            if (!failure) {
              const auto& task = layout.tasks[static_cast<std::size_t>(p.task)];
              std::string msg = "The robot cannot " + where(static_cast<Step>(k), p, scene, task.target) +
                                ": " + sol.error().message() + ".";
              if (k >= static_cast<int>(Step::kTransfer)) {
                msg = too_high_first(layout, static_cast<std::size_t>(&p - layout.placements.data()), scene, msg);
              }
              failure = Error(ErrorCode::kInfeasible, msg).about(p.object);
            }
            break;
          }
          cost += robot::joint_distance(q, *sol);
          q = *sol;
          cyc[static_cast<std::size_t>(k)] = Motion{p.object, static_cast<Step>(k),
                                                    kClosed[static_cast<std::size_t>(k)],
                                                    poses[static_cast<std::size_t>(k)], q};
        }
        if (!ok) continue;
        const Pose& X_grasp = poses[static_cast<std::size_t>(Step::kDescend)];
        const bool hits = jaws_hit(geometry, X_grasp, X_grasp, p, *o, boxes, self) ||
                          jaws_hit(geometry, X_grasp, poses[static_cast<std::size_t>(Step::kRelease)], p, *o, boxes, self);
        if (std::make_pair(hits, cost) < std::make_pair(turn_hits, turn_cost) || !std::isfinite(turn_cost)) {
          turn_cost = cost;
          turn_best = cyc;
          turn_hits = hits;
        }
      }
      // The quarter turn only where it spares a neighbour the first grip hits (or reaches where
      // the first does not).
      if (!std::isfinite(turn_cost)) continue;
      if (!std::isfinite(best_cost) || (best_hits && !turn_hits)) {
        best_cost = turn_cost;
        best = turn_best;
        best_hits = turn_hits;
      }
    }
    if (!std::isfinite(best_cost)) return *failure;
    for (auto& m : best) out.push_back(m);
    prev = best.back().joints;
    boxes[self] = o->box_at(p.X_W_to);
  }
  return out;
}

}  // namespace mortar::plan
