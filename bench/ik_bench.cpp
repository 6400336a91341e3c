// Kinematics speed of every registered robot: our closed-form IK (OPW, the UR family's) and FK
// against orocos-KDL on the same URDF chain (ChainIkSolverPos_LMA seeded from a nearby
// configuration, ChainFkSolverPos_recursive), the same random reachable poses, in the same run.
// Reports items/s (one item = one pose solved) and the worst single call.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <map>
#include <string>
#include <random>
#include <vector>

#include "mortar/robot/kinematics.hpp"
#include "mortar/robot/registry.hpp"

namespace {

using mortar::Pose;
using mortar::robot::Arm;
using mortar::robot::Joints;
using mortar::robot::kAxes;
using mortar::robot::RobotModel;
using mortar::robot::robot_model;

// Every registered robot, by benchmark argument (0, 1, 2: the registry's names, sorted).
const RobotModel& robot_at(const benchmark::State& state) {
  return robot_model(mortar::robot::known_robots().at(static_cast<std::size_t>(state.range(0))));
}

KDL::Frame kdl_frame(const mortar::Vec3& xyz, const mortar::Vec3& rpy) {
  return KDL::Frame(KDL::Rotation::RPY(rpy.x(), rpy.y(), rpy.z()), KDL::Vector(xyz.x(), xyz.y(), xyz.z()));
}

// The robot's URDF joint chain as a KDL chain (each URDF joint origin becomes the tip frame of
// the segment before it; KDL joints rotate in place), as tests/robot/kdl_agreement_test.cpp.
KDL::Chain urdf_chain(const RobotModel& model) {
  const auto& d = model.description();
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), kdl_frame(d.joints[0].origin, d.joints[0].origin_rpy)));
  for (int i = 0; i < kAxes; ++i) {
    const auto& j = d.joints[static_cast<std::size_t>(i)];
    const KDL::Frame tip = i + 1 < kAxes
                               ? kdl_frame(d.joints[static_cast<std::size_t>(i) + 1].origin,
                                           d.joints[static_cast<std::size_t>(i) + 1].origin_rpy)
                               : kdl_frame(d.X_6F.translation(), mortar::matrix_to_rpy(d.X_6F.linear()));
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Vector::Zero(), KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z()), KDL::Joint::RotAxis), tip));
  }
  return chain;
}

KDL::Frame to_kdl(const Pose& X) {
  KDL::Frame F;
  for (int r = 0; r < 3; ++r) {
    F.p(r) = X.translation()[r];
    for (int c = 0; c < 3; ++c) F.M(r, c) = X.linear()(r, c);
  }
  return F;
}

KDL::JntArray to_kdl(const Joints& q) {
  KDL::JntArray j(kAxes);
  for (int i = 0; i < kAxes; ++i) j(i) = q[i];
  return j;
}

// Random configurations within limits (|A5| ≥ 5°), their poses, and seeds 0.1 rad away.
struct Cases {
  std::vector<Joints> q, seed;
  std::vector<Pose> X;
  std::vector<KDL::Frame> F;
  std::vector<KDL::JntArray> q_kdl, seed_kdl;
};

Cases make_cases(const RobotModel& kr) {
  {
    constexpr int kCount = 1024;
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> noise(-0.1, 0.1);
    Cases out;
    while (static_cast<int>(out.q.size()) < kCount) {
      Joints q{};
      for (int i = 0; i < kAxes; ++i) {
        std::uniform_real_distribution<double> u(kr.limits()[i].min, kr.limits()[i].max);
        q[i] = u(rng);
      }
      if (std::abs(q[4]) < mortar::deg_to_rad(5.0)) continue;
      Joints seed = q;
      for (double& v : seed) v += noise(rng);
      out.q.push_back(q);
      out.seed.push_back(seed);
      out.X.push_back(kr.flange_pose(q));
      out.F.push_back(to_kdl(out.X.back()));
      out.q_kdl.push_back(to_kdl(q));
      out.seed_kdl.push_back(to_kdl(seed));
    }
    return out;
  }
}

// The same poses and seeds for mortar and KDL, per robot.
const Cases& cases(const RobotModel& model) {
  static std::map<std::string, Cases> all;
  auto it = all.find(model.name());
  if (it == all.end()) it = all.emplace(model.name(), make_cases(model)).first;
  return it->second;
}

// Worst single call [µs] over all cases (each the fastest of 3 tries, to skip preemptions).
template <typename F>
double worst_call_us(std::size_t n, F&& call) {
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double best = 1e300;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      call(i);
      const auto t1 = std::chrono::steady_clock::now();
      best = std::min(best, std::chrono::duration<double, std::micro>(t1 - t0).count());
    }
    worst = std::max(worst, best);
  }
  return worst;
}

void BM_MortarInverseAll(benchmark::State& state) {
  const RobotModel& kr = robot_at(state);
  state.SetLabel(kr.name());
  const Cases& c = cases(kr);
  std::size_t i = 0, sols = 0;
  for (auto _ : state) {
    auto s = kr.inverse(c.X[i]);
    sols += s.size();
    benchmark::DoNotOptimize(s);
    i = (i + 1) % c.X.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solutions"] = static_cast<double>(sols) / static_cast<double>(state.iterations());
  state.counters["worst_us"] = worst_call_us(
      c.X.size(), [&](std::size_t k) { benchmark::DoNotOptimize(kr.inverse(c.X[k])); });
}
BENCHMARK(BM_MortarInverseAll)->DenseRange(0, 2);

void BM_MortarArmSolve(benchmark::State& state) {
  const Arm arm(robot_at(state), Pose::Identity(), Pose::Identity());
  state.SetLabel(arm.model().name());
  const Cases& c = cases(arm.model());
  std::size_t i = 0, ok = 0;
  for (auto _ : state) {
    auto q = arm.solve(c.X[i], c.seed[i]);
    ok += q.has_value();
    benchmark::DoNotOptimize(q);
    i = (i + 1) % c.X.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
  state.counters["worst_us"] = worst_call_us(
      c.X.size(), [&](std::size_t k) { benchmark::DoNotOptimize(arm.solve(c.X[k], c.seed[k])); });
}
BENCHMARK(BM_MortarArmSolve)->DenseRange(0, 2);

void BM_KdlLmaIk(benchmark::State& state) {
  const RobotModel& model = robot_at(state);
  state.SetLabel(model.name());
  const KDL::Chain chain = urdf_chain(model);
  KDL::ChainIkSolverPos_LMA lma(chain);  // defaults: eps 1e-5, 500 iterations
  const Cases& c = cases(model);
  KDL::JntArray out(kAxes);
  std::size_t i = 0, ok = 0;
  for (auto _ : state) {
    const int rc = lma.CartToJnt(c.seed_kdl[i], c.F[i], out);
    ok += rc >= 0;
    benchmark::DoNotOptimize(out.data.data());
    i = (i + 1) % c.F.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["success"] = static_cast<double>(ok) / static_cast<double>(state.iterations());
  state.counters["worst_us"] = worst_call_us(c.F.size(), [&](std::size_t k) {
    benchmark::DoNotOptimize(lma.CartToJnt(c.seed_kdl[k], c.F[k], out));
  });
}
BENCHMARK(BM_KdlLmaIk)->DenseRange(0, 2);

void BM_MortarFk(benchmark::State& state) {
  const RobotModel& kr = robot_at(state);
  state.SetLabel(kr.name());
  const Cases& c = cases(kr);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kr.flange_pose(c.q[i]));
    i = (i + 1) % c.q.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MortarFk)->DenseRange(0, 2);

void BM_KdlFk(benchmark::State& state) {
  const RobotModel& model = robot_at(state);
  state.SetLabel(model.name());
  const KDL::Chain chain = urdf_chain(model);
  KDL::ChainFkSolverPos_recursive fk(chain);
  const Cases& c = cases(model);
  KDL::Frame F;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(c.q_kdl[i], F);
    benchmark::DoNotOptimize(F);
    i = (i + 1) % c.q_kdl.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KdlFk)->DenseRange(0, 2);

}  // namespace
