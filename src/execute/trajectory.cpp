// Trajectories for a plan: Cartesian lines tracked by seeded IK, joint-space moves with raised
// alternatives, blends at the via points, near time-optimal timing within the axis limits, every
// configuration collision-checked.
#include "mortar/execute/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "blend.hpp"
#include "mortar/execute/collision.hpp"
#include "path.hpp"
#include "timing.hpp"

namespace mortar::execute {

std::string to_string(SegmentKind k) {
  switch (k) {
    case SegmentKind::kApproach: return "approach";
    case SegmentKind::kDescend: return "descend";
    case SegmentKind::kGrasp: return "grasp";
    case SegmentKind::kLift: return "lift";
    case SegmentKind::kTransfer: return "transfer";
    case SegmentKind::kPlace: return "place";
    case SegmentKind::kRelease: return "release";
    case SegmentKind::kRetreat: return "retreat";
    case SegmentKind::kHome: return "home";
  }
  return "approach";
}

robot::RobotGeometry make_geometry(const scene::Scene& scene) {
  return robot::RobotGeometry(scene.robot_model().description(), scene.robot().X_FT, scene.robot().gripper);
}

// ---------------------------------------------------------------------------------------------
// Trajectory evaluation.

double Trajectory::duration() const {
  return segments.empty() ? 0.0 : segments.back().start + segments.back().duration;
}

const Segment* Trajectory::segment_at(double t) const {
  if (segments.empty()) return nullptr;
  auto it = std::upper_bound(segments.begin(), segments.end(), t,
                             [](double x, const Segment& s) { return x < s.start; });
  if (it == segments.begin()) return &segments.front();
  return &*std::prev(it);
}

robot::Joints Trajectory::at(double t) const {
  const Segment* s = segment_at(t);
  if (!s) return home;
  if (s->run < 0) return s->path.back();
  return internal::run_at(runs[static_cast<std::size_t>(s->run)], t);
}

robot::Joints Trajectory::velocity_at(double t) const {
  const Segment* s = segment_at(t);
  robot::Joints v{};
  if (s && s->run >= 0) internal::run_at(runs[static_cast<std::size_t>(s->run)], t, &v);
  return v;
}

robot::Joints Trajectory::acceleration_at(double t) const {
  const Segment* s = segment_at(t);
  robot::Joints v{}, a{};
  if (s && s->run >= 0) internal::run_at(runs[static_cast<std::size_t>(s->run)], t, &v, &a);
  return a;
}

std::vector<Sample> Trajectory::sample(double period) const {
  std::vector<Sample> out;
  const double T = duration();
  if (segments.empty() || period <= 0) return out;
  const auto n = static_cast<std::size_t>(std::floor(T / period + 1e-9));
  out.reserve(n + 2);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * period;
    out.push_back({t, at(t)});
  }
  if (out.back().t < T - 1e-9) out.push_back({T, at(T)});
  return out;
}

// ---------------------------------------------------------------------------------------------
// Planning.

namespace {

using internal::Failure;
using robot::Joints;

// Boxes of every scene object where it stands now, for finding what an object rests on.
struct State {
  std::vector<Box> boxes;
  // Indices of the objects `b` rests on (−1: the floor).
  std::vector<int> supports_of(const Box& b, int self) const {
    std::vector<int> out;
    for (std::size_t j = 0; j < boxes.size(); ++j) {
      if (static_cast<int>(j) == self) continue;
      if (std::abs(boxes[j].top_z() - b.bottom_z()) <= 0.003 && footprints_overlap(b, boxes[j])) {
        out.push_back(static_cast<int>(j));
      }
    }
    if (std::abs(b.bottom_z()) <= 0.003) out.push_back(-1);
    return out;
  }
};

std::string capitalized(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

std::string metres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

Pose raised(const Pose& X, double h) {
  Pose out = X;
  out.translation().z() += h;
  return out;
}

class Planner {
 public:
  Planner(const plan::Layout& layout, const scene::Scene& scene, const robot::Arm& arm,
          const std::vector<plan::Motion>& motions, const Settings& settings)
      : layout_(layout),
        scene_(scene),
        arm_(arm),
        motions_(motions),
        settings_(settings),
        geometry_(make_geometry(scene)),
        world_(scene, geometry_),
        tools_{arm, world_, settings},
        chain_tools_{arm, world_, settings, internal::scaled_limits(arm.model(), settings.speed), scene.zones()} {
    for (const auto& o : scene.objects()) state_.boxes.push_back(o.box());
    world_.use_clearance_bounds(settings.clearance_bounds);
  }

  Expected<Trajectory> run() {
    if (settings_.speed <= 0.0 || settings_.speed > 1.0) {
      return Error(ErrorCode::kUsage, "The speed setting must be in (0, 1] (a fraction of the axis speeds); it is " +
                                          std::to_string(settings_.speed) + ".");
    }
    if (motions_.size() != layout_.placements.size() * plan::kStepsPerCycle) {
      return Error(ErrorCode::kInternal, "The motions do not match the placements (" + std::to_string(motions_.size()) +
                                             " motions for " + std::to_string(layout_.placements.size()) + " placements).");
    }
    traj_.speed = settings_.speed;
    traj_.home = arm_.model().home();
    Joints q = traj_.home;
    Pose X = arm_.tcp_pose(q);
    for (std::size_t i = 0; i < layout_.placements.size(); ++i) {
      if (auto ok = placement(i, q, X); !ok) return ok.error();
    }
    // Back home.
    if (!layout_.placements.empty()) {
      const std::string& last = layout_.placements.back().object;
      const Joints qh = traj_.home;
      if (auto ok = connect(q, X, qh, arm_.tcp_pose(qh), SegmentKind::kHome, SegmentKind::kHome,
                            SegmentKind::kHome, {}, {}, false, static_cast<int>(layout_.placements.size()) - 1,
                            last, "returning home after " + last, 0.0);
          !ok) {
        return ok.error();
      }
      flush();
      traj_.segments.back().placement = -1;
    }
    flush();
    // Each placement's time: from the start of its approach to the end of its retreat.
    for (std::size_t i = 0; i < layout_.placements.size(); ++i) {
      double start = -1, end = 0;
      for (const Segment& s : traj_.segments) {
        if (s.placement != static_cast<int>(i) || s.kind == SegmentKind::kHome) continue;
        if (start < 0) start = s.start;
        end = s.start + s.duration;
      }
      traj_.cycles.push_back({layout_.placements[i].object, std::max(0.0, start), end - std::max(0.0, start)});
    }
    traj_.checked_samples = world_.checks();
    return std::move(traj_);
  }

 private:
  const plan::Motion& motion(std::size_t i, plan::Step s) const {
    return motions_[i * plan::kStepsPerCycle + static_cast<std::size_t>(s)];
  }

  // A checked path joins the chain of pieces since the last exact stop; a dwell (one
  // configuration: the gripper acts) ends that chain, which is then blended and timed.
  void add(SegmentKind kind, int placement, const std::string& object, bool closed, bool cartesian,
           std::vector<Joints> path) {
    if (path.size() > 1) {
      chain_.push_back({kind, placement, object, closed, cartesian, std::move(path)});
      return;
    }
    flush();
    Segment s;
    s.kind = kind;
    s.placement = placement;
    s.object = object;
    s.gripper_closed = closed;
    s.cartesian = cartesian;
    s.start = time_;
    s.duration = settings_.dwell;
    s.target = path.front();
    s.path = std::move(path);
    s.jaw_opening = world_.jaw_opening();
    time_ += s.duration;
    traj_.segments.push_back(std::move(s));
  }

  // Blends and times the chain (the world as it stands: what the gripper holds now).
  void flush() {
    const std::size_t first = traj_.segments.size();
    time_ = internal::add_chain(std::move(chain_), chain_tools_, traj_, time_);
    chain_.clear();
    for (std::size_t k = first; k < traj_.segments.size(); ++k) traj_.segments[k].jaw_opening = world_.jaw_opening();
  }

  Error failure(const Failure& f, const std::string& doing, const std::string& object,
                const std::string& tail = "") const {
    std::string msg = capitalized(doing) + ", " + f.describe() + tail + ".";
    if (f.contact) msg += contact_advice(*f.contact);
    return Error(ErrorCode::kInfeasible, msg).about(object);
  }

  // A straight line that must end at the keyframe q_end (the planner's IK of that pose).
  Expected<std::vector<Joints>> line_to(const Joints& q0, const Pose& X0, const Pose& X1, const Joints& q_end,
                                        const Allowed& allowed, const std::string& doing,
                                        const std::string& object) {
    auto path = tools_.line(q0, X0, X1, allowed);
    if (!path) return failure(path.error(), doing, object);
    Joints& last = path->back();
    for (int j = 0; j < robot::kAxes; ++j) {
      if (std::abs(last[static_cast<std::size_t>(j)] - q_end[static_cast<std::size_t>(j)]) > 1e-4) {
        Failure f;
        f.kind = Failure::Kind::kJump;
        f.axis = j + 1;
        f.angle = std::abs(last[static_cast<std::size_t>(j)] - q_end[static_cast<std::size_t>(j)]);
        return failure(f, doing, object, " to end in the planned configuration");
      }
    }
    last = q_end;
    return std::move(*path);
  }

  // The failure a refusal names: the first one met, unless a later one is a collision and it is not.
  static void keep_first(std::optional<Failure>& first, const Failure& f) {
    if (!first || (!first->contact && f.contact)) first = f;
  }

  // From (q0, X0) to (q1, X1): a Cartesian rise by `extra` above X0 (none when extra is 0), a
  // joint-space move to `rise1 + extra` above X1, and a Cartesian descent into X1. The extra
  // heights of Settings::extra_heights are tried in turn, then each again with the arm folded to
  // turn axis 1 (joint_route); the first route that is free is taken. When none is, the failure
  // reported is the first collision met (else the first failure).
  Status connect(const Joints& q0, const Pose& X0, const Joints& q1, const Pose& X1, SegmentKind rise_kind,
                 SegmentKind move_kind, SegmentKind descend_kind, const Allowed& rise_allowed,
                 const Allowed& descend_allowed, bool closed, int placement, const std::string& object,
                 const std::string& doing, double rise1) {
    std::optional<Failure> first;
    double tried = 0.0;
    // One route: a rise by `extra0` above X0, a joint move, a descent of `extra1` (plus rise1) into X1.
    auto route = [&](double extra0, double extra1, bool fold) {
      std::vector<Joints> up, down;
      Joints a = q0, b = q1;
      if (extra0 > 0.0) {
        auto p = tools_.line(q0, X0, raised(X0, extra0), rise_allowed);
        if (!p) {
          keep_first(first, p.error());
          return false;
        }
        up = std::move(*p);
        a = up.back();
      }
      const double h1 = rise1 + extra1;
      if (h1 > 0.0) {
        auto p = tools_.line(q1, X1, raised(X1, h1), descend_allowed);
        if (!p) {
          keep_first(first, p.error());
          return false;
        }
        down = std::move(*p);
        std::reverse(down.begin(), down.end());
        b = down.front();
      }
      auto moves = joint_route(a, b, fold, first);
      if (!moves) return false;
      if (!up.empty()) add(rise_kind, placement, object, closed, true, std::move(up));
      // The configurations each move checked: the knots of the path a blend may cut into.
      for (auto& m : *moves) add(move_kind, placement, object, closed, false, std::move(m));
      if (!down.empty()) add(descend_kind, placement, object, closed, true, std::move(down));
      return true;
    };
    // Every raised route straight across first; only then the same ones folded (see joint_route).
    for (int pass = 0; pass < 2 * static_cast<int>(settings_.extra_heights.size()); ++pass) {
      const bool fold = pass >= static_cast<int>(settings_.extra_heights.size());
      const double extra = settings_.extra_heights[static_cast<std::size_t>(pass) % settings_.extra_heights.size()];
      tried = std::max(tried, extra);
      if (route(extra, extra, fold)) return Ok{};
    }
    // Last, for a place near the top of the reach (a tall tower), where no raise above it can be
    // reached: raise only at the start, then move across and down into the place.
    for (double extra : settings_.extra_heights) {
      if (extra <= 0.0) continue;
      for (bool fold : {false, true}) {
        if (route(extra, 0.0, fold)) return Ok{};
      }
    }
    std::string tail;
    if (settings_.extra_heights.size() > 1) {
      tail = ", on every route tried (up to " + metres(tried) +
             " higher than the direct one, and folded into the home posture to turn axis 1)";
    }
    return failure(*first, doing, object, tail);
  }

  // The joint-space moves from a to b: the direct one; `fold`, the way a programmer routes past
  // a tall obstacle beside the robot: fold into the home posture (axes 2-6) where a stands, turn
  // axis 1 there, and unfold into b. None when that route is not free; `first` keeps the first
  // failure (a collision wins over any other).
  std::optional<std::vector<std::vector<Joints>>> joint_route(const Joints& a, const Joints& b, bool fold,
                                                             std::optional<Failure>& first) {
    Joints fold_a = traj_.home, fold_b = traj_.home;
    fold_a[0] = a[0];
    fold_b[0] = b[0];
    const std::vector<Joints> route = fold ? std::vector<Joints>{a, fold_a, fold_b, b} : std::vector<Joints>{a, b};
    std::vector<std::vector<Joints>> moves;
    for (std::size_t k = 0; k + 1 < route.size(); ++k) {
      if (internal::max_change(route[k], route[k + 1]) <= 1e-9) continue;
      auto m = tools_.joint_move(route[k], route[k + 1], {});
      if (!m) {
        keep_first(first, m.error());
        return std::nullopt;
      }
      moves.push_back(std::move(*m));
    }
    return moves;
  }

  Status placement(std::size_t i, Joints& q, Pose& X) {
    const plan::Placement& p = layout_.placements[i];
    const int oi = scene_.index_of(p.object);
    if (oi < 0) return Error(ErrorCode::kInternal, "The plan names " + p.object + ", which is not in the scene.");
    const scene::Object& o = scene_.objects()[static_cast<std::size_t>(oi)];
    const std::string& from = scene_.support_of(p.object);
    const std::string& target = layout_.tasks[static_cast<std::size_t>(p.task)].target;
    const std::string pick_words = p.object + (from.empty() ? "" : " on " + from);
    const int pi = static_cast<int>(i);

    const plan::Motion& mA = motion(i, plan::Step::kApproach);
    const plan::Motion& mD = motion(i, plan::Step::kDescend);
    const plan::Motion& mL = motion(i, plan::Step::kLift);
    const plan::Motion& mT = motion(i, plan::Step::kTransfer);

    // The jaws come down open for this object: set where the arm stands (at home before the
    // first pick, as the program starts; above the last release otherwise, a dwell of its own).
    if (auto ok = open_for_pick(i, q, pick_words); !ok) return ok.error();
    // Approach: from wherever the arm is to above the pick.
    if (auto ok = connect(q, X, mA.joints, mA.X_W_tcp, SegmentKind::kApproach, SegmentKind::kApproach,
                          SegmentKind::kApproach, {}, {}, false, pi, p.object, "reaching for " + pick_words, 0.0);
        !ok) {
      return ok.error();
    }
    // Descend and grasp.
    Allowed at_pick;
    at_pick.gripper = {oi};
    auto down = line_to(mA.joints, mA.X_W_tcp, mD.X_W_tcp, mD.joints, at_pick,
                        "lowering the gripper onto " + pick_words, p.object);
    if (!down) return down.error();
    add(SegmentKind::kDescend, pi, p.object, false, true, std::move(*down));
    add(SegmentKind::kGrasp, pi, p.object, true, false, {mD.joints});  // the chain so far: blended open
    if (auto ok = move_jaws(mD.joints, jaw_opening(i, true), at_pick, "closing the gripper on " + pick_words, p.object);
        !ok) {
      return ok.error();
    }
    traj_.segments.back().jaw_opening = world_.jaw_opening();
    const Box from_box = o.box_at(p.X_W_from);
    Allowed lifting = at_pick;
    lifting.carried = state_.supports_of(from_box, oi);
    world_.attach(oi, mD.X_W_tcp.inverse(Eigen::Isometry) * p.X_W_from);

    // Lift.
    auto up = line_to(mD.joints, mD.X_W_tcp, mL.X_W_tcp, mL.joints, lifting,
                      "lifting " + p.object + (from.empty() ? "" : " off " + from), p.object);
    if (!up) return up.error();
    add(SegmentKind::kLift, pi, p.object, true, true, std::move(*up));

    // Transfer through a via point above the place pose, then the final descent.
    const Box to_box = o.box_at(p.X_W_to);
    Allowed landing;
    landing.carried = state_.supports_of(to_box, oi);
    if (auto ok = connect(mL.joints, mL.X_W_tcp, mT.joints, mT.X_W_tcp, SegmentKind::kTransfer, SegmentKind::kTransfer,
                          SegmentKind::kPlace, {}, landing, true, pi, p.object,
                          "carrying " + p.object + (target.empty() ? "" : " over to " + target), settings_.clearance);
        !ok) {
      return ok.error();
    }
    // Release and retreat.
    add(SegmentKind::kRelease, pi, p.object, false, false, {mT.joints});
    world_.detach(p.X_W_to);
    state_.boxes[static_cast<std::size_t>(oi)] = to_box;
    Allowed leaving;
    leaving.gripper = {oi};
    // The jaws open by the clearance to let go: no wider, since placed neighbours may stand that
    // close. Where the next pick needs them wider and they have room here, they open that far
    // now, which spares a stop above; where it does not, they open for it above (open_for_pick).
    const double release = jaw_opening(i, false);
    if (auto ok = move_jaws(mT.joints, release, leaving,
                            "opening the gripper to release " + p.object + (target.empty() ? "" : " on " + target),
                            p.object);
        !ok) {
      return ok.error();
    }
    if (i + 1 < layout_.placements.size() && jaw_opening(i + 1, false) > release) {
      if (!move_jaws(mT.joints, jaw_opening(i + 1, false), leaving, "opening the gripper wider", p.object)) {
        world_.set_jaw_opening(release);  // only the checks moved them: they stay as released
      }
    }
    traj_.segments.back().jaw_opening = world_.jaw_opening();
    const Pose X_retreat = raised(mT.X_W_tcp, settings_.clearance);
    auto back = tools_.line(mT.joints, mT.X_W_tcp, X_retreat, leaving);
    if (!back) {
      return failure(back.error(), "pulling the gripper back from " + p.object + (target.empty() ? "" : " on " + target),
                     p.object);
    }
    q = back->back();
    X = X_retreat;
    add(SegmentKind::kRetreat, pi, p.object, false, true, std::move(*back));
    return Ok{};
  }

  // Placement i's object's width across the jaws' closing axis (the flange's x at the grasp) [m].
  double across_jaws(std::size_t i) const {
    const plan::Placement& p = layout_.placements[i];
    const scene::Object* o = scene_.find(p.object);
    if (!o) return 0.0;
    const Vec3 a = p.X_W_from.linear().transpose() * motion(i, plan::Step::kDescend).X_W_tcp.linear().col(0);
    return a.cwiseAbs().dot(o->size);
  }
  double jaw_opening(std::size_t i, bool closed) const {
    return geometry_.gripper().opening(across_jaws(i), closed);
  }

  // The jaws set to placement i's opening for the descent at configuration q, where the arm
  // stands before its approach (checked: the jaws are solids of the tool at every opening).
  // Where they change after an earlier release, the arm stops for it: a dwell of the approach.
  Status open_for_pick(std::size_t i, const Joints& q, const std::string& pick_words) {
    const double opening = jaw_opening(i, false);
    if (opening == world_.jaw_opening()) return Ok{};
    const std::string& object = layout_.placements[i].object;
    if (i > 0) flush();  // the chain since the release, at the opening it was checked with
    if (auto ok = move_jaws(q, opening, {}, "opening the gripper for " + pick_words, object); !ok) return ok.error();
    if (i > 0) add(SegmentKind::kApproach, static_cast<int>(i), object, false, false, {q});
    return Ok{};
  }

  // The jaws moved to `opening` at configuration q, every place they pass checked: steps of at
  // most half a jaw's thickness, so that the jaw's places overlap and cover all it sweeps.
  Status move_jaws(const Joints& q, double opening, const Allowed& allowed, const std::string& doing,
                   const std::string& object) {
    const double from = world_.jaw_opening();
    const double step = geometry_.gripper().jaw_thickness / 2;
    const int n = static_cast<int>(std::ceil(std::abs(opening - from) / step));  // 0: they stay
    for (int k = 1; k <= n; ++k) {
      world_.set_jaw_opening(k == n ? opening : from + (opening - from) * k / n);  // ends exactly there
      if (auto c = world_.check(q, allowed)) {
        Failure f;
        f.contact = *c;
        return failure(f, doing, object);
      }
    }
    return Ok{};
  }

  const plan::Layout& layout_;
  const scene::Scene& scene_;
  const robot::Arm& arm_;
  const std::vector<plan::Motion>& motions_;
  const Settings& settings_;
  robot::RobotGeometry geometry_;
  CollisionWorld world_;
  internal::PathTools tools_;
  internal::ChainTools chain_tools_;
  std::vector<internal::Piece> chain_;
  State state_;
  Trajectory traj_;
  double time_ = 0.0;
};

nlohmann::json joints_deg(const Joints& q) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : q) a.push_back(std::round(rad_to_deg(x) * 1e6) / 1e6);
  return a;
}

// x rounded to `unit` (a negative power of ten), printed without binary noise.
double round_to(double x, double unit) {
  const double per = std::round(1.0 / unit);
  return std::round(x * per) / per;
}

}  // namespace

Expected<Trajectory> plan_trajectory(const plan::Layout& layout, const scene::Scene& scene, const robot::Arm& arm,
                                     const std::vector<plan::Motion>& motions, const Settings& settings) {
  Planner planner(layout, scene, arm, motions, settings);
  return planner.run();
}

nlohmann::json trajectory_to_json(const Trajectory& trajectory, double period) {
  using nlohmann::json;
  json segments = json::array();
  for (const Segment& s : trajectory.segments) {
    segments.push_back({{"kind", to_string(s.kind)},
                        {"object", s.object},
                        {"gripper", s.gripper_closed ? "closed" : "open"},
                        {"path", s.path.size() == 1 ? "dwell" : s.cartesian ? "cartesian" : "joint"},
                        {"start_s", round_to(s.start, 1e-6)},
                        {"duration_s", round_to(s.duration, 1e-6)},
                        {"blend_m", round_to(s.blend, 1e-4)},
                        {"jaw_opening_m", round_to(s.jaw_opening, 1e-5)}});
    if (s.max_tcp_speed > 0.0) {
      segments.back()["max_tcp_speed"] = s.max_tcp_speed;
      segments.back()["zone"] = s.zone;
    }
  }
  json samples = json::array();
  for (const Sample& s : trajectory.sample(period)) {
    samples.push_back({{"t", round_to(s.t, 1e-6)}, {"joints_deg", joints_deg(s.q)}});
  }
  return {{"duration_s", round_to(trajectory.duration(), 1e-6)},
          {"speed", trajectory.speed},
          {"sample_period_s", period},
          {"checked_samples", trajectory.checked_samples},
          {"segments", std::move(segments)},
          {"samples", std::move(samples)}};
}

nlohmann::json cycle_times_to_json(const Trajectory& trajectory) {
  using nlohmann::json;
  json per = json::array();
  for (const CycleTime& c : trajectory.cycles) {
    per.push_back({{"object", c.object}, {"start_s", round_to(c.start, 1e-3)}, {"seconds", round_to(c.duration, 1e-3)}});
  }
  return {{"total_s", round_to(trajectory.duration(), 1e-3)}, {"speed", trajectory.speed}, {"placements", std::move(per)}};
}

}  // namespace mortar::execute
