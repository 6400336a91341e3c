// Forward and inverse kinematics in controller angles, joint limits, solution choice and reach
// checks over the closed-form kernels: OPW (opw.cpp) and the UR family's (ur.cpp).
#include "mortar/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "opw.hpp"
#include "ur.hpp"

namespace mortar::robot {
namespace {

using internal::ModelAngles;

// Tolerances of the solver (not of the caller's task).
constexpr double kLimitSlack = 1e-9;    // [rad]: values this close outside a limit are clamped
constexpr double kSameSolution = 1e-9;  // [rad]: two solutions closer than this are one
constexpr double kTurn = 2.0 * kPi;

// Angle wrapped to (−π, π], for angles within (−5π, 5π] (all the kernel produces); branch-free,
// as the branches of a loop mispredict on every other pose.
double wrap(double a) noexcept {
  for (int round = 0; round < 2; ++round) {
    a -= kTurn * static_cast<double>(a > kPi);
    a += kTurn * static_cast<double>(a <= -kPi);
  }
  return a;
}

ModelAngles to_model(const OpwParameters& p, const Joints& q) noexcept {
  ModelAngles t{};
  for (int i = 0; i < kAxes; ++i) t[i] = p.signs[i] * q[i] - p.offsets[i];
  return t;
}

Joints to_controller(const OpwParameters& p, const ModelAngles& t) noexcept {
  Joints q{};
  for (int i = 0; i < kAxes; ++i) q[i] = wrap((t[i] + p.offsets[i]) * p.signs[i]);
  return q;
}

// a and b with every angle in (−π, π]: equal up to a turn.
bool same_joints(const Joints& a, const Joints& b) noexcept {
  for (int i = 0; i < kAxes; ++i) {
    const double d = std::abs(a[i] - b[i]);
    if (d > kSameSolution && d < kTurn - kSameSolution) return false;
  }
  return true;
}

// Base solutions (each angle in (−π, π]), confirmed by FK in the kernel, without duplicates.
struct BaseSolutions {
  std::array<Joints, 8> q;  // entries [count, 8) unused and uninitialised
  std::array<bool, 8> singular_wrist;
  int count = 0;
};

// Turn variants v + 2πn, n = −kMaxTurns…kMaxTurns, cover axis ranges up to ±(2·kMaxTurns + 1)·180°
// for v in (−π, π]; ±900° is beyond any industrial arm's axis (the KR 60-3 has ±350°).
constexpr int kMaxTurns = 2;
using TurnValues = std::array<double, 2 * kMaxTurns + 1>;

// The values v + 2πn within [lo, hi], ascending (a value up to kLimitSlack outside is clamped).
// Branch-free: every candidate is written, and the count moves on only for those within limits.
int turn_variants(double v, const AxisLimit& lim, TurnValues& out) noexcept {
  const double lo = lim.min - kLimitSlack, hi = lim.max + kLimitSlack;
  int n = 0;
  for (int k = -kMaxTurns; k <= kMaxTurns; ++k) {
    const double x = v + k * kTurn;
    out[n] = std::min(std::max(x, lim.min), lim.max);
    n += static_cast<int>(x >= lo) & static_cast<int>(x <= hi);
  }
  return n;
}

// Whether some turn of v lies within the limit (with kLimitSlack).
bool any_turn_within(double v, const AxisLimit& lim) noexcept {
  TurnValues values;
  return turn_variants(wrap(v), lim, values) > 0;
}

void add_unique(BaseSolutions& out, const Joints& q, bool singular) noexcept {
  for (int j = 0; j < out.count; ++j)
    if (same_joints(out.q[j], q)) return;
  out.q[out.count] = q;
  out.singular_wrist[out.count] = singular;
  ++out.count;
}

// `arm_limits`: drop OPW arm solutions whose axes 1…3 break their limits before solving their
// wrists (the UR kernel has no such split).
BaseSolutions base_solutions(const RobotModel& model, const Pose& X_BF, bool arm_limits) noexcept {
  BaseSolutions out;
  out.count = 0;
  if (model.solver() == Solver::kUr) {
    internal::UrSolutions raw;
    internal::ur_inverse(model.ur(), model.description().X_B_solver.inverse(Eigen::Isometry) * X_BF, raw);
    for (int i = 0; i < raw.count; ++i) {
      Joints q = raw.theta[i];
      for (double& x : q) x = wrap(x);
      add_unique(out, q, raw.singular_wrist[i]);
    }
    return out;
  }
  const OpwParameters& p = model.opw();
  internal::OpwArmSolutions arm;
  internal::opw_arm(p, X_BF, arm);
  internal::OpwSolutions raw;
  raw.count = 0;
  for (int a = 0; a < arm.count; ++a) {
    if (arm_limits) {
      const double theta[3] = {arm.arm[a].theta1, arm.arm[a].theta2, arm.arm[a].theta3};
      bool ok = true;
      for (int i = 0; i < 3 && ok; ++i)
        ok = any_turn_within((theta[i] + p.offsets[i]) * p.signs[i], model.limits()[i]);
      if (!ok) continue;
    }
    internal::opw_wrist(p, X_BF, arm.arm[a], raw);
  }
  for (int i = 0; i < raw.count; ++i) {
    add_unique(out, to_controller(p, raw.theta[i]), raw.singular_wrist[i]);  // confirmed by the kernel
  }
  return out;
}

// How far v (or its nearest turn) is outside the limit [rad], and that value and limit.
struct Violation {
  double amount = 0.0;
  double value = 0.0;
  double limit = 0.0;
};
Violation violation(double v, const AxisLimit& lim) noexcept {
  Violation best{std::numeric_limits<double>::infinity(), v, lim.min};
  for (double turns = -2.0; turns <= 2.0; turns += 1.0) {
    const double x = v + turns * kTurn;
    Violation cand{0.0, x, 0.0};
    if (x < lim.min) cand = {lim.min - x, x, lim.min};
    if (x > lim.max) cand = {x - lim.max, x, lim.max};
    if (cand.amount < best.amount) best = cand;
  }
  return best;
}

// "35°", "35.5°": the fewest decimals (up to 3) that show the value.
std::string format_deg(double rad) {
  const double deg = rad_to_deg(rad);
  char buf[32];
  for (int decimals = 0; decimals <= 3; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, deg);
    if (std::abs(std::strtod(buf, nullptr) - deg) < 1e-9) break;
  }
  return std::string(buf) + "°";
}

// "35.4°": as many decimals (up to 3) as it takes to look different from `other`.
std::string format_deg_apart(double rad, double other_rad) {
  const double deg = rad_to_deg(rad);
  const double other = rad_to_deg(other_rad);
  char buf[32];
  for (int decimals = 0; decimals <= 3; ++decimals) {
    std::snprintf(buf, sizeof buf, "%.*f", decimals, deg);
    char other_buf[32];
    std::snprintf(other_buf, sizeof other_buf, "%.*f", decimals, other);
    if (std::string(buf) != other_buf) break;
  }
  return std::string(buf) + "°";
}

std::string format_m(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, m >= 0.01 || m == 0.0 ? "%.2f" : "%.3f", m);
  return buf;
}

std::string format_xyz(const Vec3& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f, %.3f) m", p.x(), p.y(), p.z());
  return buf;
}

// θ3 limits of the model from the A3 controller limits.
internal::ElbowRange elbow_range(const RobotModel& model) noexcept {
  const OpwParameters& p = model.opw();
  const AxisLimit& a3 = model.limits()[2];
  const double t_a = p.signs[2] * a3.min - p.offsets[2];
  const double t_b = p.signs[2] * a3.max - p.offsets[2];
  return internal::opw_elbow_range(p, std::min(t_a, t_b), std::max(t_a, t_b));
}

// The turn of v within the limit nearest to `target`; false when no turn is within it.
bool nearest_turn(double v, const AxisLimit& lim, double target, double& out) noexcept {
  TurnValues values;
  const int n = turn_variants(v, lim, values);
  if (n == 0) return false;
  out = values[0];
  for (int i = 1; i < n; ++i)
    if (std::abs(values[i] - target) < std::abs(out - target)) out = values[i];
  return true;
}

double joint_distance_sq(const Joints& a, const Joints& b) noexcept {
  constexpr std::array<double, kAxes> kWeight = {1.0, 1.0, 1.0, 0.5, 0.5, 0.5};
  double sum = 0.0;
  for (int i = 0; i < kAxes; ++i) sum += kWeight[i] * (a[i] - b[i]) * (a[i] - b[i]);
  return sum;
}

// closest(inverse(X_BF), previous) without listing every turn variant: the weighted distance
// is a sum over axes, so each axis takes its turn nearest to `previous` on its own. A singular
// wrist (A5 ≈ 0) fixes only A4 + A6: A4 stays where it was and A6 takes the rest.
std::optional<Joints> closest_solution(const RobotModel& model, const Pose& X_BF,
                                       const Joints& previous) noexcept {
  const BaseSolutions base = base_solutions(model, X_BF, true);
  const auto& lim = model.limits();
  std::optional<Joints> best;
  double best_d = 0.0;
  for (int s = 0; s < base.count; ++s) {
    Joints q{};
    bool ok = true;
    for (int i = 0; i < kAxes && ok; ++i)
      ok = nearest_turn(base.q[s][i], lim[i], previous[i], q[i]);
    if (!ok) continue;
    if (base.singular_wrist[s] && model.solver() == Solver::kOpw) {
      const double sum = base.q[s][3] + base.q[s][5];
      const double a4 = std::clamp(previous[3], lim[3].min, lim[3].max);
      double a6 = 0.0;
      if (nearest_turn(wrap(sum - a4), lim[5], previous[5], a6)) {
        q[3] = a4;
        q[5] = a6;
      }
    }
    const double d = joint_distance_sq(q, previous);
    if (!best || d < best_d) {
      best = q;
      best_d = d;
    }
  }
  return best;
}

// Why a UR arm cannot reach X_BF at all: its wrist 2 centre too near the base axis, or the
// shoulder-to-wrist distance outside what the upper arm and forearm span.
ReachProblem ur_reach_problem(const RobotModel& m, const Pose& X_BF) noexcept {
  const UrParameters& p = m.ur();
  internal::UrSolutions raw;
  internal::ur_inverse(p, m.description().X_B_solver.inverse(Eigen::Isometry) * X_BF, raw);
  const double longest = std::abs(p.a2) + std::abs(p.a3);
  const double shortest = std::abs(std::abs(p.a2) - std::abs(p.a3));
  if (raw.planar_distance > longest) {
    ReachProblem r{ReachProblem::Kind::kTooFar};
    r.distance = raw.planar_distance - longest;
    r.reach = m.reach();
    return r;
  }
  ReachProblem r{ReachProblem::Kind::kTooClose};
  if (raw.planar_distance >= 0.0 && raw.planar_distance < shortest) {
    r.distance = shortest - raw.planar_distance;
    r.reach = shortest;
  } else {  // the wrist is within |d4| of the base axis (or the wrist cannot turn that way)
    r.distance = std::max(0.0, std::abs(p.d4) - raw.axis_distance);
    r.reach = std::abs(p.d4);
  }
  return r;
}

}  // namespace

std::string to_string(Solver solver) { return solver == Solver::kOpw ? "opw" : "ur"; }

std::string to_string(ReachProblem::Kind kind) {
  switch (kind) {
    case ReachProblem::Kind::kTooFar:
      return "too_far";
    case ReachProblem::Kind::kTooClose:
      return "too_close";
    case ReachProblem::Kind::kJointLimit:
      return "joint_limit";
  }
  return "unknown";
}

std::string describe(const ReachProblem& problem) {
  switch (problem.kind) {
    case ReachProblem::Kind::kTooFar:
      return "it is " + format_m(problem.distance) + " m beyond the arm's " +
             format_m(problem.reach) + " m reach";
    case ReachProblem::Kind::kTooClose:
      return "it is " + format_m(problem.distance) + " m too close to the shoulder: the folded " +
             "arm keeps its wrist at least " + format_m(problem.reach) + " m from the A2 axis";
    case ReachProblem::Kind::kJointLimit: {
      const std::string value = format_deg_apart(problem.value, problem.limit);
      const bool symmetric =
          std::abs(problem.range_min + problem.range_max) < 1e-12 && problem.range_max > 0.0;
      const auto signed_deg = [](double rad) { return (rad > 0.0 ? "+" : "") + format_deg(rad); };
      const std::string limit = symmetric ? "±" + format_deg(problem.range_max)
                                          : signed_deg(problem.limit) + " (range " +
                                                signed_deg(problem.range_min) + " to " +
                                                signed_deg(problem.range_max) + ")";
      return "it would need A" + std::to_string(problem.axis) + " = " + value +
             ", beyond its limit of " + limit;
    }
  }
  return "it cannot be reached";
}

RobotModel::RobotModel(RobotDescription description) : d_(std::move(description)) {}

double RobotModel::reach() const {
  if (d_.solver == Solver::kUr) return std::abs(d_.ur.a2) + std::abs(d_.ur.a3) + d_.ur.d6;
  // Horizontal reach of the wrist centre from the A1 axis at shoulder height: the shoulder offset
  // plus the stretched (as far as A3 allows) upper arm and forearm. 2.0327 m for the KR 60-3.
  return internal::opw_shoulder_offset(d_.opw) + elbow_range(*this).max;
}

Pose RobotModel::flange_pose(const Joints& q) const noexcept {
  if (d_.solver == Solver::kUr) return d_.X_B_solver * internal::ur_forward(d_.ur, q);
  return internal::opw_forward(d_.opw, to_model(d_.opw, q));
}

std::vector<Joints> RobotModel::inverse_unlimited(const Pose& X_BF) const {
  const BaseSolutions base = base_solutions(*this, X_BF, false);
  return {base.q.begin(), base.q.begin() + base.count};
}

std::vector<Joints> RobotModel::inverse(const Pose& X_BF) const {
  const BaseSolutions base = base_solutions(*this, X_BF, true);
  // Each axis's turn variants within its limits, per base solution.
  std::array<std::array<TurnValues, kAxes>, 8> values;
  std::array<std::array<int, kAxes>, 8> n{};
  std::size_t total = 0;
  for (int s = 0; s < base.count; ++s) {
    std::size_t combinations = 1;
    for (int i = 0; i < kAxes; ++i) {
      n[s][i] = turn_variants(base.q[s][i], d_.limits[i], values[s][i]);
      combinations *= static_cast<std::size_t>(n[s][i]);
    }
    total += combinations;
  }
  std::vector<Joints> out;
  out.reserve(total);
  for (int s = 0; s < base.count; ++s) {
    if (total == 0) break;
    bool any = true;
    for (int i = 0; i < kAxes; ++i) any = any && n[s][i] > 0;
    if (!any) continue;
    // Every combination: start from the first variants, then for each axis with more, repeat
    // the block built so far once per further value.
    const std::size_t first = out.size();
    Joints& q0 = out.emplace_back();
    for (int i = 0; i < kAxes; ++i) q0[i] = values[s][i][0];
    for (int i = 0; i < kAxes; ++i) {
      const std::size_t block = out.size() - first;
      for (int k = 1; k < n[s][i]; ++k) {
        for (std::size_t j = 0; j < block; ++j) {
          Joints& q = out.emplace_back(out[first + j]);  // capacity reserved: no reallocation
          q[i] = values[s][i][k];
        }
      }
    }
  }
  return out;
}

bool RobotModel::within_limits(const Joints& q, double tol) const noexcept {
  for (int i = 0; i < kAxes; ++i)
    if (!(q[i] >= d_.limits[i].min - tol && q[i] <= d_.limits[i].max + tol)) return false;
  return true;
}

double joint_distance(const Joints& a, const Joints& b) {
  return std::sqrt(joint_distance_sq(a, b));
}

std::optional<Joints> closest(const std::vector<Joints>& solutions, const Joints& previous) {
  if (solutions.empty()) return std::nullopt;
  const Joints* best = &solutions.front();
  double best_d = joint_distance_sq(*best, previous);
  for (const Joints& q : solutions) {
    const double d = joint_distance_sq(q, previous);
    if (d < best_d) {
      best = &q;
      best_d = d;
    }
  }
  return *best;
}

Pose Arm::tcp_pose(const Joints& q) const noexcept {
  return X_WB_ * model_->flange_pose(q) * X_FT_;
}

Expected<Joints> Arm::solve(const Pose& X_WT, const Joints& previous) const {
  if (!X_WT.matrix().allFinite()) {
    return Error(ErrorCode::kUsage, "the TCP target given to robot \"" + model_->name() +
                                        "\" is not a finite pose (it contains NaN or infinity); "
                                        "pass a pose in metres");
  }
  const Pose X_BF = X_BW_ * X_WT * X_TF_;
  if (std::optional<Joints> q = closest_solution(*model_, X_BF, previous)) return *q;

  const std::optional<ReachProblem> problem = reach_problem(X_WT);
  std::string why = problem ? describe(*problem) : "no solution was found";
  std::string advice = "move the target or the robot";
  if (problem && problem->kind == ReachProblem::Kind::kTooFar)
    advice = "move the target closer to the robot, or the robot closer to it";
  if (problem && problem->kind == ReachProblem::Kind::kTooClose)
    advice = "move the target further from the robot's base";
  if (problem && problem->kind == ReachProblem::Kind::kJointLimit)
    advice = "change the target's orientation or approach direction";
  return Error(ErrorCode::kInfeasible,
               "the robot \"" + model_->name() + "\" cannot put its TCP at " +
                   format_xyz(X_WT.translation()) + " in the world: " + why + "; " + advice);
}

std::optional<ReachProblem> Arm::reach_problem(const Pose& X_WT) const {
  const Pose X_BF = X_BW_ * X_WT * X_TF_;
  const RobotModel& m = *model_;
  if (!m.inverse(X_BF).empty()) return std::nullopt;
  if (m.solver() == Solver::kUr && m.inverse_unlimited(X_BF).empty()) return ur_reach_problem(m, X_BF);

  const internal::ElbowRange elbow = elbow_range(m);
  const internal::ShoulderDistances d = internal::opw_shoulder_distances(m.opw(), X_BF);
  constexpr double kGeomSlack = 1e-9;  // [m]
  if (d.valid) {
    const auto fits = [&](double s) {
      return s >= elbow.min - kGeomSlack && s <= elbow.max + kGeomSlack;
    };
    if (!fits(d.front) && !fits(d.back)) {
      const double nearest = std::min(d.front, d.back);
      if (nearest > elbow.max) {
        ReachProblem p{ReachProblem::Kind::kTooFar};
        p.distance = nearest - elbow.max;
        p.reach = m.reach();
        return p;
      }
      // The largest distance that is still inside the inner zone is the nearest to feasible.
      double inside = 0.0;
      for (double s : {d.front, d.back})
        if (s < elbow.min) inside = std::max(inside, s);
      ReachProblem p{ReachProblem::Kind::kTooClose};
      p.distance = elbow.min - inside;
      p.reach = elbow.min;
      return p;
    }
  }

  // Reachable in space: find the solution that breaks the limits least, and its worst axis.
  ReachProblem best{ReachProblem::Kind::kJointLimit};
  double best_total = std::numeric_limits<double>::infinity();
  for (const Joints& q : m.inverse_unlimited(X_BF)) {
    double total = 0.0;
    Violation worst{-1.0};
    int worst_axis = 0;
    for (int i = 0; i < kAxes; ++i) {
      const Violation v = violation(q[i], m.limits()[i]);
      total += v.amount;
      if (v.amount > worst.amount) {
        worst = v;
        worst_axis = i;
      }
    }
    if (total < best_total) {
      best_total = total;
      best.axis = worst_axis + 1;
      best.value = worst.value;
      best.limit = worst.limit;
      best.range_min = m.limits()[worst_axis].min;
      best.range_max = m.limits()[worst_axis].max;
    }
  }
  if (best.axis == 0) {  // no solution at all: only when the wrist centre is on the A1 axis
    ReachProblem p{ReachProblem::Kind::kTooClose};
    p.distance = elbow.min;
    p.reach = elbow.min;
    return p;
  }
  return best;
}

}  // namespace mortar::robot
