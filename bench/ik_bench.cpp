// Kinematics speed: our closed-form IK and FK against orocos-KDL (ChainIkSolverPos_LMA seeded
// from a nearby configuration, ChainFkSolverPos_recursive) on the same random reachable poses.
// Reports items/s (one item = one pose solved) and the worst single call.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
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

// The URDF joint table of the shared spec KUKA_KR60_3.md, as a KDL chain (each URDF joint
// origin becomes the tip frame of the segment before it; KDL joints rotate in place).
KDL::Chain kr60_chain() {
  const double rows[kAxes][6] = {
      {0.0, 0.0, 0.815, 0, 0, -1},   {0.350, 0.0, 0.0, 0, 1, 0}, {0.850, 0.0, 0.0, 0, 1, 0},
      {0.820, 0.0, 0.145, -1, 0, 0}, {0.0, 0.0, 0.0, 0, 1, 0},   {0.0, 0.0, 0.0, -1, 0, 0},
  };
  const KDL::Frame flange_tool0 = KDL::Frame(KDL::Vector(0.170, 0.0, 0.0)) *
                                  KDL::Frame(KDL::Rotation::RPY(0.0, mortar::kPi / 2, 0.0));
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                KDL::Frame(KDL::Vector(rows[0][0], rows[0][1], rows[0][2]))));
  for (int i = 0; i < kAxes; ++i) {
    const KDL::Frame tip =
        i + 1 < kAxes ? KDL::Frame(KDL::Vector(rows[i + 1][0], rows[i + 1][1], rows[i + 1][2]))
                      : flange_tool0;
    chain.addSegment(KDL::Segment(
        KDL::Joint(KDL::Vector::Zero(), KDL::Vector(rows[i][3], rows[i][4], rows[i][5]),
                   KDL::Joint::RotAxis),
        tip));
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

const Cases& cases() {
  static const Cases c = [] {
    constexpr int kCount = 1024;
    const RobotModel& kr = robot_model("kuka_kr60_3");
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
  }();
  return c;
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
  const RobotModel& kr = robot_model("kuka_kr60_3");
  const Cases& c = cases();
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
BENCHMARK(BM_MortarInverseAll);

void BM_MortarArmSolve(benchmark::State& state) {
  const Arm arm(robot_model("kuka_kr60_3"), Pose::Identity(), Pose::Identity());
  const Cases& c = cases();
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
BENCHMARK(BM_MortarArmSolve);

void BM_KdlLmaIk(benchmark::State& state) {
  const KDL::Chain chain = kr60_chain();
  KDL::ChainIkSolverPos_LMA lma(chain);  // defaults: eps 1e-5, 500 iterations
  const Cases& c = cases();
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
BENCHMARK(BM_KdlLmaIk);

void BM_MortarFk(benchmark::State& state) {
  const RobotModel& kr = robot_model("kuka_kr60_3");
  const Cases& c = cases();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(kr.flange_pose(c.q[i]));
    i = (i + 1) % c.q.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_MortarFk);

void BM_KdlFk(benchmark::State& state) {
  const KDL::Chain chain = kr60_chain();
  KDL::ChainFkSolverPos_recursive fk(chain);
  const Cases& c = cases();
  KDL::Frame F;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(c.q_kdl[i], F);
    benchmark::DoNotOptimize(F);
    i = (i + 1) % c.q_kdl.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_KdlFk);

}  // namespace
