#pragma once
// Time-parameterised, collision-checked motion for a whole plan.
//
// Every placement's cycle is made of these segments:
//   approach  joint-space move from where the arm is to above the pick
//   descend   straight line down to the grasp                        (Cartesian)
//   grasp     the gripper closes (dwell)
//   lift      straight line up by the clearance                      (Cartesian)
//   transfer  joint-space move to a via point above the place pose (raised, or preceded by a
//             higher lift, when the direct route collides)
//   place     straight line down from the via point to the place pose (Cartesian)
//   release   the gripper opens (dwell)
//   retreat   straight line up by the clearance                      (Cartesian)
// and a last joint-space move back to the robot's home.
//
// The arm stops exactly where the gripper acts (the grasp and the set-down) and at home; every
// other segment end is a via point it passes without stopping, through a blend: the corner is
// cut where the TCP comes within Segment::blend of the via point, by a cubic in joint space from
// the entry to the exit point (the parabolic blend: the first piece's motion eased off while the
// second's starts), whose TCP stays within that radius, and every configuration of that swept
// blend is collision-checked (with the free-space margin). A blend that would hit something is
// tried smaller, down the list of Settings::blend_radii, and at last becomes an exact stop. No
// blend cuts into the first or last Settings::straight_lead of a line out of or into an exact
// stop: the load leaves its support and comes down onto its place straight.
//
// Each stretch from rest to rest (a Run) is timed near time-optimally within every axis's
// speed and acceleration limit (the robot's limits times Settings::speed): the path
// parameterisation by reachability on the spline through its checked configurations, checked
// between them (see src/execute/timing.hpp). Inside a reduced-speed zone of the scene the TCP
// moves at most at the zone's max_tcp_speed. Along Cartesian segments the joint path is tracked
// by IK seeded from the previous sample (no branch flips; a segment whose joints jump is
// rejected).
//
// Every configuration the arm passes through is collision-checked at ≤ Settings::check_step of
// TCP travel and ≤ Settings::check_angle per joint.
#include <array>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/robot/geometry.hpp"
#include "mortar/robot/kinematics.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::execute {

enum class SegmentKind { kApproach, kDescend, kGrasp, kLift, kTransfer, kPlace, kRelease, kRetreat, kHome };
std::string to_string(SegmentKind k);

struct Settings {
  // Fraction of the robot's axis speeds and accelerations (AxisLimit), in (0, 1].
  double speed = 0.30;
  double check_step = 0.01;               // [m] TCP travel between checked configurations
  double check_angle = deg_to_rad(1.0);   // [rad] per joint between checked configurations
  double clearance = 0.15;                // [m] approach, lift and retreat height (as in plan)
  // [m] extra height of the transfer's via point tried in turn when the direct route collides.
  std::vector<double> extra_heights = {0.0, 0.20, 0.45, 0.80};
  double dwell = 0.5;                     // [s] the gripper closing or opening
  // [m] blend radii tried at a via point, largest first (each at most 45 % of the segments on
  // either side: 6.5 cm is the largest that fits the planner's 15 cm clearance lines); the
  // exported programs carry the one chosen (KRL $APO.CDIS, RAPID zonedata, URScript r).
  std::vector<double> blend_radii = {0.10, 0.08, 0.065, 0.06, 0.05, 0.04, 0.03, 0.02, 0.01};
  // [m] the straight line out of an exact stop where the gripper acts (the lift, the retreat) and
  // into one (the descent, the set-down) keeps at least this much of itself: no blend cuts into
  // it. The load rises that far straight up before it may move sideways, and comes down the last
  // of it straight onto its place: 8 cm clears the paper's 6.5 cm bricks beside it by 1.5 cm.
  double straight_lead = 0.08;
  // A Cartesian step of 1 mm that turns any joint by more than this is a branch flip or a
  // singularity: the segment is rejected [rad].
  double jump_angle = deg_to_rad(5.0);
  // Clearance bounds in the collision checks (CollisionWorld::use_clearance_bounds): they answer
  // only where the exact test would say the same, so the trajectory does not depend on this;
  // off, every query takes the exact test (for benchmarks and tests that compare the two).
  bool clearance_bounds = true;
};

// A stretch of motion from rest to rest: the knots of its joint path (the checked
// configurations, blends included), the chord length s along it, and when the arm passes each.
struct Run {
  std::vector<robot::Joints> q;
  std::vector<robot::Joints> dq;  // dq/ds at each knot (the spline's tangents)
  std::vector<double> s;          // [rad] chord length in joint space
  std::vector<double> t;          // [s]
  std::vector<double> sdot2;      // (ds/dt)² at each knot [rad²/s²]
};

struct Segment {
  SegmentKind kind = SegmentKind::kApproach;
  int placement = -1;        // index into the layout; −1 for the move home
  std::string object;
  bool gripper_closed = false;
  bool cartesian = false;
  double start = 0.0;        // [s]
  double duration = 0.0;     // [s]
  // The configurations the arm passes in this segment, in order (one for a dwell): from the
  // middle of the blend at its start (or its start point) to the middle of the blend at its end.
  std::vector<robot::Joints> path;
  robot::Joints target{};    // the programmed end point (the via point a blend passes near)
  double blend = 0.0;        // [m] the blend radius at the end; 0: an exact stop
  // [m/s] the TCP speed cap of a reduced-speed zone this segment passes through; 0: none
  double max_tcp_speed = 0.0;
  std::string zone;          // that zone's name
  int run = -1;              // index into Trajectory::runs; −1 for a dwell
  // [m] the gripper's jaw opening throughout (their inner faces from the TCP axis; a dwell where
  // they close or open: the opening they end with), as the collision checks tested it
  double jaw_opening = 0.0;
};

// The time one placement takes, from the start of its approach to the end of its retreat.
struct CycleTime {
  std::string object;
  double start = 0.0;     // [s]
  double duration = 0.0;  // [s]
};

struct Sample {
  double t = 0.0;  // [s]
  robot::Joints q{};
};

struct Trajectory {
  std::vector<Segment> segments;
  std::vector<Run> runs;
  std::vector<CycleTime> cycles;
  double speed = 0.0;                  // the Settings::speed it was made with
  robot::Joints home{};                // the robot's home: where it starts and ends
  std::size_t checked_samples = 0;     // configurations collision-checked to make it

  bool empty() const { return segments.empty(); }
  double duration() const;             // [s]
  // Position, velocity and the segment at time t (clamped to [0, duration()]).
  robot::Joints at(double t) const;
  robot::Joints velocity_at(double t) const;
  robot::Joints acceleration_at(double t) const;
  const Segment* segment_at(double t) const;
  // Samples every `period` seconds, plus the very end.
  std::vector<Sample> sample(double period) const;
};

// Plans, times and checks the motion of `motions` (plan::plan_motions() of `layout`). Fails with
// kInfeasible and a sentence naming the object, the step and what would be hit
// ("Lifting brick_7 over to Table_2, the forearm would hit brick_4 …"), about that object.
Expected<Trajectory> plan_trajectory(const plan::Layout& layout, const scene::Scene& scene,
                                     const robot::Arm& arm, const std::vector<plan::Motion>& motions,
                                     const Settings& settings = {});

// The robot geometry of a scene: the arm it names, with its tool deciding the gripper.
robot::RobotGeometry make_geometry(const scene::Scene& scene);

// {"duration_s", "speed", "segments": [{"kind", …, "blend_m"[, "max_tcp_speed", "zone"]}],
//  "samples": [{"t", "joints_deg"}]}.
nlohmann::json trajectory_to_json(const Trajectory& trajectory, double period = 0.02);
// {"total_s", "placements": [{"object", "start_s", "seconds"}]}.
nlohmann::json cycle_times_to_json(const Trajectory& trajectory);

}  // namespace mortar::execute
