// Closed-form inverse kinematics of the Universal Robots arms, derived here from UR's standard
// DH convention (the structure K. P. Hawkins describes in "Analytic Inverse Kinematics for the
// Universal Robots UR-5/UR-10 Arms", Georgia Tech, 2013): axes 2, 3 and 4 are parallel, so
//  - the wrist 2 centre p05 = p06 − d6·z6 lies |d4| off the plane of the arm: θ1 (two values);
//  - the tool's rotation seen from the frame of axis 1 is Rz(θ2 + θ3 + θ4)·Ry(−θ5)·Rz(θ6), a
//    ZYZ turn: θ5 (two values) and θ6;
//  - what is left is a planar two-link arm to the wrist 1 axis: θ3 (two values), θ2, and θ4
//    from the sum θ2 + θ3 + θ4.
// Every solution is confirmed by forward kinematics before it is returned.
#include "ur.hpp"

#include <algorithm>
#include <cmath>

namespace mortar::robot::internal {
namespace {

constexpr double kConfirmTol = 1e-8;   // [m], [rad]
constexpr double kSlack = 1e-10;       // arguments of asin/acos this far outside ±1 are clamped

constexpr std::array<double, kAxes> kAlpha = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

// Rz(θ)·Tz(d)·Tx(a)·Rx(α)
Pose dh(double theta, double d, double a, double alpha) noexcept {
  const double ct = std::cos(theta), st = std::sin(theta);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Pose X = Pose::Identity();
  X.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  X.translation() = Vec3(a * ct, a * st, d);
  return X;
}

std::array<double, kAxes> d_of(const UrParameters& p) { return {p.d1, 0.0, 0.0, p.d4, p.d5, p.d6}; }
std::array<double, kAxes> a_of(const UrParameters& p) { return {0.0, p.a2, p.a3, 0.0, 0.0, 0.0}; }

bool clamped(double x, double& out) noexcept {
  if (!(x >= -1.0 - kSlack && x <= 1.0 + kSlack)) return false;  // also rejects NaN
  out = std::clamp(x, -1.0, 1.0);
  return true;
}

}  // namespace

Pose ur_forward(const UrParameters& p, const Joints& q) noexcept {
  const auto d = d_of(p);
  const auto a = a_of(p);
  Pose X = Pose::Identity();
  for (int i = 0; i < kAxes; ++i) X = X * dh(q[i], d[i], a[i], kAlpha[i]);
  return X;
}

void ur_inverse(const UrParameters& p, const Pose& X, UrSolutions& out) noexcept {
  out.count = 0;
  out.planar_distance = -1.0;
  const Mat3& R = X.linear();
  const Vec3 p06 = X.translation();
  const Vec3 p05 = p06 - p.d6 * R.col(2);
  const double r = std::hypot(p05.x(), p05.y());
  out.axis_distance = r;
  double sin_off = 0.0;
  if (!(r > 0.0) || !clamped(p.d4 / r, sin_off)) return;
  const double phi = std::atan2(p05.y(), p05.x());
  const double off = std::asin(sin_off);
  const double reach_max = std::abs(p.a2) + std::abs(p.a3);
  const double reach_min = std::abs(std::abs(p.a2) - std::abs(p.a3));
  double best_gap = INFINITY;

  for (double t1 : {phi + off, phi + kPi - off}) {
    // R_16 = R_01ᵀ·R = Rz(θ2 + θ3 + θ4)·Ry(−θ5)·Rz(θ6): |sin θ5| from the two components of the
    // tool axis across the parallel axes, accurate near the singular wrist where acos is not.
    const Mat3 R16 = dh(t1, p.d1, 0.0, kAlpha[0]).linear().transpose() * R;
    const double a5 = std::atan2(std::hypot(R16(0, 2), R16(1, 2)), R16(2, 2));
    const Pose X_10 = dh(t1, p.d1, 0.0, kAlpha[0]).inverse(Eigen::Isometry);
    // X_14 for the wrist angles θ5, θ6, and the cos θ3 the planar arm then needs.
    const auto arm_frame = [&](double t5, double t6) {
      return X_10 * X * (dh(t5, p.d5, 0.0, kAlpha[4]) * dh(t6, p.d6, 0.0, kAlpha[5])).inverse(Eigen::Isometry);
    };
    const auto elbow_cos = [&](const Pose& X_14) {
      const Vec3 p13 = X_14 * Vec3(0.0, -p.d4, 0.0);
      return (p13.x() * p13.x() + p13.y() * p13.y() - p.a2 * p.a2 - p.a3 * p.a3) / (2.0 * p.a2 * p.a3);
    };
    for (double t5 : {a5, -a5}) {
      const double s5 = std::sin(t5);
      if (t5 < 0.0 && std::abs(s5) < kUrWristSingularSin) continue;  // the same wrist as +a5
      const bool singular = std::abs(s5) < kUrWristSingularSin;
      // At the singular wrist the tool axis is parallel to axes 2–4 and θ6 trades against
      // θ2 + θ3 + θ4: a whole family of solutions. The one taken puts the planar arm's target
      // nearest the middle of its reach (cos θ3 nearest 0), θ6 in 1° steps.
      double t6 = 0.0;
      if (!singular) {
        t6 = std::atan2(-R16(2, 1) / s5, R16(2, 0) / s5);  // sin(−θ5) = −s5
      } else {
        double best = INFINITY;
        for (int k = -179; k <= 180; ++k) {
          const double cos3 = std::abs(elbow_cos(arm_frame(t5, deg_to_rad(k))));
          if (cos3 < best) {
            best = cos3;
            t6 = deg_to_rad(k);
          }
        }
      }
      const Pose X_14 = arm_frame(t5, t6);
      const Vec3 p13 = X_14 * Vec3(0.0, -p.d4, 0.0);
      const double s_sq = p13.x() * p13.x() + p13.y() * p13.y();
      const double s = std::sqrt(s_sq);
      const double gap = s > reach_max ? s - reach_max : s < reach_min ? reach_min - s : 0.0;
      if (gap < best_gap) {
        best_gap = gap;
        out.planar_distance = s;
      }
      double c3 = 0.0;
      if (!clamped(elbow_cos(X_14), c3)) continue;
      const double a3 = std::acos(c3);
      for (double t3 : {a3, -a3}) {
        const double t2 =
            std::atan2(p13.y(), p13.x()) - std::atan2(p.a3 * std::sin(t3), p.a2 + p.a3 * std::cos(t3));
        const double t234 = std::atan2(X_14.linear()(1, 0), X_14.linear()(0, 0));
        const Joints q = {t1, t2, t3, t234 - t2 - t3, t5, t6};
        const Pose X_fk = ur_forward(p, q);
        if (!((X_fk.translation() - p06).norm() <= kConfirmTol &&
              (X_fk.linear() - R).norm() <= kConfirmTol)) {
          continue;
        }
        if (out.count == static_cast<int>(out.theta.size())) return;
        out.theta[out.count] = q;
        out.singular_wrist[out.count] = singular;
        ++out.count;
      }
    }
  }
}

}  // namespace mortar::robot::internal
