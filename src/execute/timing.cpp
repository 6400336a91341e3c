// Time-optimal path parameterisation by reachability on the knots of a joint spline, checked and
// slowed between the knots.
#include "timing.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace mortar::execute::internal {

namespace {

using robot::Joints;
constexpr std::size_t kAxes = static_cast<std::size_t>(robot::kAxes);
constexpr double kInf = std::numeric_limits<double>::infinity();
// The passes aim this far inside the limits; the check between knots uses the limits themselves.
constexpr double kAim = 0.96;
// [rad] the longest grid interval: longer ones get knots on the spline in between.
constexpr double kMaxInterval = 0.03;
constexpr int kRepairRounds = 24;
constexpr double kTiny = 1e-12;

double distance(const Joints& a, const Joints& b) {
  double d = 0;
  for (std::size_t j = 0; j < kAxes; ++j) d += (a[j] - b[j]) * (a[j] - b[j]);
  return std::sqrt(d);
}

// Three-point tangents dq/ds of the knots (one-sided at the ends).
void tangents(Run& r) {
  const std::size_t n = r.q.size();
  r.dq.assign(n, Joints{});
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < kAxes; ++j) {
      if (k == 0) {
        r.dq[k][j] = (r.q[1][j] - r.q[0][j]) / (r.s[1] - r.s[0]);
      } else if (k + 1 == n) {
        r.dq[k][j] = (r.q[k][j] - r.q[k - 1][j]) / (r.s[k] - r.s[k - 1]);
      } else {
        const double h0 = r.s[k] - r.s[k - 1], h1 = r.s[k + 1] - r.s[k];
        const double d0 = (r.q[k][j] - r.q[k - 1][j]) / h0, d1 = (r.q[k + 1][j] - r.q[k][j]) / h1;
        r.dq[k][j] = (d0 * h1 + d1 * h0) / (h0 + h1);
      }
    }
  }
}

void chord_lengths(Run& r) {
  r.s.assign(r.q.size(), 0.0);
  for (std::size_t k = 1; k < r.q.size(); ++k) r.s[k] = r.s[k - 1] + distance(r.q[k - 1], r.q[k]);
}

// Bounds on s̈ at one grid point, u ∈ [lo(x), hi(x)], each the extreme of lines c0 + c1·x: per
// axis, −a ≤ q'·u + q''·x ≤ a with the spline's q'' of the interval before the knot and of the
// one after it. Both sides share c0 = ∓a/|q'|, so for x ≥ 0 the lower bound is the line of the
// larger slope and the upper one that of the smaller: one line each per axis, exactly.
struct Bounds {
  std::array<double, kAxes> lo0{}, lo1{}, hi0{}, hi1{};
  std::array<bool, kAxes> has{};   // the axis moves along the path here (|q'| > 0)
  double x_max = kInf;             // ṡ² allowed by speeds, caps and the axes that do not move
  double lo(double x) const {
    double v = -kInf;
    for (std::size_t j = 0; j < kAxes; ++j) if (has[j]) v = std::max(v, lo0[j] + lo1[j] * x);
    return v;
  }
  double hi(double x) const {
    double v = kInf;
    for (std::size_t j = 0; j < kAxes; ++j) if (has[j]) v = std::min(v, hi0[j] + hi1[j] * x);
    return v;
  }
  // The least x > 0 at which a lower line reaches an upper one (∞ when none does). A pair's
  // crossing is divided out only when it could be below the least so far: num > m·slope·(1 +
  // 1e-12) means num/slope > m even after rounding, so this is exactly the least division.
  double crossing() const {
    double m = kInf;
    for (std::size_t i = 0; i < kAxes; ++i) {
      if (!has[i]) continue;
      for (std::size_t k = 0; k < kAxes; ++k) {
        if (!has[k]) continue;
        const double slope = lo1[i] - hi1[k];
        if (slope <= kTiny) continue;
        const double num = hi0[k] - lo0[i];
        if (num > m * slope * (1.0 + 1e-12)) continue;
        m = std::min(m, num / slope);
      }
    }
    return m;
  }
};

Bounds bounds(const Joints& d1, const Joints& d2_before, const Joints& d2_after, const AxisLimits& lim, double aim) {
  Bounds b;
  for (std::size_t j = 0; j < kAxes; ++j) {
    const double a = aim * lim.acceleration[j], v = aim * lim.speed[j];
    if (std::abs(d1[j]) < 1e-9) {
      for (double d2 : {d2_before[j], d2_after[j]}) {
        if (std::abs(d2) > kTiny) b.x_max = std::min(b.x_max, a / std::abs(d2));
      }
      continue;
    }
    b.has[j] = true;
    b.x_max = std::min(b.x_max, (v / d1[j]) * (v / d1[j]));
    // −a ≤ d1·u + d2·x ≤ a
    // (−a)/d = −(a/d) exactly: one division for both.
    b.lo0[j] = (d1[j] > 0 ? -a : a) / d1[j];
    b.hi0[j] = -b.lo0[j];
    const double before = -d2_before[j] / d1[j], after = -d2_after[j] / d1[j];
    b.lo1[j] = std::max(before, after);
    b.hi1[j] = std::min(before, after);
  }
  // Where lo(x) ≤ hi(x) still holds: every pair of a lower and an upper line (true at x = 0).
  b.x_max = std::min(b.x_max, b.crossing());
  return b;
}

// Whether two doubles are the same to the bit (so that +0 and −0, which == confuses, differ).
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// The reachability passes: ṡ² at every knot, from rest to rest, under caps on ṡ². `back` (the
// backward pass) and `x` (the result) hold the last call's values, or zeros before the first;
// only caps[lo..hi] changed since. Each pass is recomputed where it can have changed and
// stops where a value comes out as it was: the backward pass below `lo` (each value depends
// only on its cap and the one above it), the forward pass above where the backward one changed
// (each depends only on the one below it and its `back`). So the values are those of a full
// pass, to the bit.
void passes(const Run& r, const std::vector<Bounds>& b, const std::vector<double>& cap, std::vector<double>& back,
            std::vector<double>& x, std::size_t lo, std::size_t hi) {
  const std::size_t n = r.q.size();
  std::size_t back_lo = n, back_hi = 0;  // where `back` changed
  for (std::size_t k = std::min(hi + 1, n - 1); k-- > 0;) {
    const double h2 = 2.0 * (r.s[k + 1] - r.s[k]);
    double v = std::min(b[k].x_max, cap[k]);
    // The largest x with lo(x) ≤ (back[k+1] − x)/h2: every lower line bounds it.
    for (std::size_t j = 0; j < kAxes; ++j) {
      if (!b[k].has[j]) continue;
      const double slope = b[k].lo1[j] + 1.0 / h2;
      const double rhs = back[k + 1] / h2 - b[k].lo0[j];
      if (slope > kTiny) v = std::min(v, rhs / slope);
    }
    v = std::max(0.0, v);
    if (same_bits(v, back[k])) {
      if (k < lo) break;
      continue;
    }
    back[k] = v;
    back_lo = k;
    back_hi = std::max(back_hi, k);
  }
  if (back_lo == n) return;  // nothing changed
  for (std::size_t k = back_lo == 0 ? 0 : back_lo - 1; k + 1 < n; ++k) {
    const double h2 = 2.0 * (r.s[k + 1] - r.s[k]);
    const double u = std::min(b[k].hi(x[k]), (back[k + 1] - x[k]) / h2);
    const double v = k + 2 == n ? 0.0 : std::clamp(x[k] + h2 * u, 0.0, back[k + 1]);
    if (same_bits(v, x[k + 1]) && k + 1 > back_hi) break;
    x[k + 1] = v;
  }
}

void times(Run& r, double t0) {
  r.t.assign(r.q.size(), t0);
  for (std::size_t k = 0; k + 1 < r.q.size(); ++k) {
    const double h = r.s[k + 1] - r.s[k];
    const double v = std::sqrt(r.sdot2[k]) + std::sqrt(r.sdot2[k + 1]);
    r.t[k + 1] = r.t[k] + (v > kTiny ? 2.0 * h / v : 0.0);
  }
}

// The largest |p| on [0, 1] of the quadratic p with p(0) = p0, p(½) = ph, p(1) = p1: at an end
// or at its vertex.
double abs_max_quadratic(double p0, double ph, double p1) {
  const double c2 = 2.0 * (p1 - 2.0 * ph + p0), c1 = p1 - p0 - c2;
  double m = std::max(std::abs(p0), std::abs(p1));
  if (std::abs(c2) > kTiny) {
    const double w = -c1 / (2.0 * c2);
    if (w > 0.0 && w < 1.0) m = std::max(m, std::abs((c2 * w + c1) * w + p0));
  }
  return m;
}

// The largest of d1(w)²·x(w) on [0, 1], d1 the quadratic through d0, dh, d1e at 0, ½, 1 and
// x = x0 + dx·w: at an end or where (d1²x)' = d1·(2·d1'·x + d1·dx) vanishes, whose second factor
// is the quadratic A·w² + B·w + C below (where d1 vanishes, d1²x is least).
double max_speed_squared(double d0, double dh, double d1e, double x0, double dx) {
  const double a2 = 2.0 * (d1e - 2.0 * dh + d0), b = d1e - d0 - a2, c = d0;
  auto at = [&](double w) {
    const double d = (a2 * w + b) * w + c;
    return d * d * std::max(0.0, x0 + dx * w);
  };
  double m = std::max(at(0.0), at(1.0));
  const double A = 5.0 * a2 * dx, B = 4.0 * a2 * x0 + 3.0 * b * dx, C = 2.0 * b * x0 + c * dx;
  auto consider = [&](double w) {
    if (w > 0.0 && w < 1.0) m = std::max(m, at(w));
  };
  if (std::abs(A) > kTiny) {
    const double disc = B * B - 4.0 * A * C;
    if (disc >= 0.0) {
      // The root of larger magnitude without cancellation, the other from the product C/A.
      const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
      consider(q / A);
      if (std::abs(q) > kTiny) consider(C / q);
    }
  } else if (std::abs(B) > kTiny) {
    consider(-C / B);
  }
  return m;
}

// How far the timing of interval k exceeds the limits between its knots: the factor its ṡ² must
// shrink by (1 when within). Within the interval s̈ = u is constant and ṡ² = x linear in w =
// (s − s_k)/h; the spline's q' is quadratic in w and q'' linear, so each axis's acceleration
// q'·u + q''·x is a quadratic and its speed² q'²·x a quintic, whose largest values are found
// exactly (at the ends or where their derivatives vanish), not by sampling: the limits hold
// everywhere between the knots.
double excess(const Run& r, std::size_t k, const AxisLimits& lim) {
  const double h = r.s[k + 1] - r.s[k];
  const double x0 = r.sdot2[k], x1 = r.sdot2[k + 1];
  const double u = (x1 - x0) / (2.0 * h);
  Joints d1_0, d2_0, d1_h, d1_1, d2_1;
  run_spline(r, k, r.s[k], &d1_0, &d2_0);
  run_spline(r, k, r.s[k] + 0.5 * h, &d1_h);
  run_spline(r, k, r.s[k + 1], &d1_1, &d2_1);
  double need = 1.0;
  for (std::size_t j = 0; j < kAxes; ++j) {
    const double acc0 = d1_0[j] * u + d2_0[j] * x0, acc1 = d1_1[j] * u + d2_1[j] * x1;
    const double acch = d1_h[j] * u + 0.5 * (d2_0[j] + d2_1[j]) * (0.5 * (x0 + x1));
    const double a = abs_max_quadratic(acc0, acch, acc1);
    const double v2 = max_speed_squared(d1_0[j], d1_h[j], d1_1[j], x0, x1 - x0);
    const double v2_lim = lim.speed[j] * lim.speed[j];
    if (v2 > v2_lim) need = std::min(need, v2_lim / v2);
    if (a > lim.acceleration[j]) need = std::min(need, lim.acceleration[j] / a);
  }
  return need;
}

// Knots on the spline between those further apart than kMaxInterval.
Run refined(const Run& coarse, std::vector<std::size_t>* kept) {
  Run r;
  r.q.push_back(coarse.q[0]);
  if (kept) kept->assign(1, 0);
  for (std::size_t k = 0; k + 1 < coarse.q.size(); ++k) {
    const double h = coarse.s[k + 1] - coarse.s[k];
    const int parts = std::max(1, static_cast<int>(std::ceil(h / kMaxInterval)));
    for (int i = 1; i < parts; ++i) r.q.push_back(run_spline(coarse, k, coarse.s[k] + h * i / parts));
    r.q.push_back(coarse.q[k + 1]);
    if (kept) kept->push_back(r.q.size() - 1);
  }
  return r;
}

}  // namespace

AxisLimits scaled_limits(const robot::RobotModel& model, double fraction) {
  AxisLimits l;
  for (std::size_t j = 0; j < kAxes; ++j) {
    l.speed[j] = fraction * model.limits()[j].max_speed;
    l.acceleration[j] = fraction * model.limits()[j].max_acceleration;
  }
  return l;
}

Joints run_spline(const Run& r, std::size_t k, double s, Joints* d1, Joints* d2) {
  const double h = r.s[k + 1] - r.s[k];
  const double u = std::clamp((s - r.s[k]) / h, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u;
  const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
  const double g00 = 6 * u2 - 6 * u, g10 = 3 * u2 - 4 * u + 1, g01 = -6 * u2 + 6 * u, g11 = 3 * u2 - 2 * u;
  const double k00 = 12 * u - 6, k10 = 6 * u - 4, k01 = -12 * u + 6, k11 = 6 * u - 2;
  Joints q{};
  for (std::size_t j = 0; j < kAxes; ++j) {
    const double p0 = r.q[k][j], p1 = r.q[k + 1][j], m0 = r.dq[k][j] * h, m1 = r.dq[k + 1][j] * h;
    q[j] = h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
    if (d1) (*d1)[j] = (g00 * p0 + g10 * m0 + g01 * p1 + g11 * m1) / h;
    if (d2) (*d2)[j] = (k00 * p0 + k10 * m0 + k01 * p1 + k11 * m1) / (h * h);
  }
  return q;
}

Run time_run(std::vector<Joints> knots, const AxisLimits& limits, double t0, const std::vector<Vec3>& tcp,
             const std::vector<TcpCap>& caps, std::vector<std::size_t>* kept, bool incremental) {
  Run coarse;
  coarse.q = std::move(knots);
  chord_lengths(coarse);
  tangents(coarse);
  // TCP caps as caps on ṡ² at the coarse knots, |dp/ds| by differences of the TCP positions.
  std::vector<double> coarse_cap(coarse.q.size(), kInf);
  for (const TcpCap& c : caps) {
    for (std::size_t k = c.first; k <= c.last && k < coarse.q.size(); ++k) {
      const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(coarse.q.size() - 1, k + 1);
      const double dp = (tcp[b] - tcp[a]).norm() / std::max(kTiny, coarse.s[b] - coarse.s[a]);
      if (dp > kTiny) coarse_cap[k] = std::min(coarse_cap[k], (kAim * c.speed / dp) * (kAim * c.speed / dp));
    }
  }
  Run r = refined(coarse, kept);
  chord_lengths(r);
  tangents(r);
  const std::size_t n = r.q.size();
  // Caps of the refined knots: those of the coarse interval they lie in, at both its ends.
  std::vector<double> cap(n, kInf);
  {
    std::size_t k = 0;
    for (std::size_t i = 0; i < n; ++i) {
      while (k + 1 < coarse.q.size() && coarse.s[k + 1] < r.s[i] - 1e-12) ++k;
      const std::size_t k1 = std::min(coarse.q.size() - 1, k + 1);
      cap[i] = std::min(coarse_cap[k], coarse_cap[k1]);
    }
  }
  std::vector<Bounds> b(n);
  for (std::size_t k = 0; k < n; ++k) {
    Joints d1, before, after;
    run_spline(r, std::min(k, n - 2), r.s[k], &d1, &after);
    if (k > 0) run_spline(r, k - 1, r.s[k], nullptr, &before);
    else before = after;
    if (k + 1 == n) after = before;
    b[k] = bounds(d1, before, after, limits, kAim);
  }
  // An interval's excess depends only on ṡ² at its two knots: one found within the limits stays
  // so while those are unchanged, and is not evaluated again.
  std::vector<double> within_at(2 * n, -1.0);
  std::vector<double> back(n, 0.0);
  r.sdot2.assign(n, 0.0);
  std::size_t capped_lo = 0, capped_hi = n - 1;  // the knots whose cap changed since the last passes
  for (int round = 0;; ++round) {
    if (!incremental) {
      std::fill(back.begin(), back.end(), 0.0);
      std::fill(r.sdot2.begin(), r.sdot2.end(), 0.0);
      capped_lo = 0;
      capped_hi = n - 1;
    }
    passes(r, b, cap, back, r.sdot2, capped_lo, capped_hi);
    capped_lo = n;
    capped_hi = 0;
    double worst = 1.0;
    bool slowed = false;
    for (std::size_t k = 0; k + 1 < n; ++k) {
      if (within_at[2 * k] == r.sdot2[k] && within_at[2 * k + 1] == r.sdot2[k + 1]) continue;
      const double need = excess(r, k, limits);
      if (need >= 1.0) {
        within_at[2 * k] = r.sdot2[k];
        within_at[2 * k + 1] = r.sdot2[k + 1];
        continue;
      }
      worst = std::min(worst, need);
      slowed = true;
      // The interval and its neighbours, so that a sharp change of s̈ there eases too.
      for (std::size_t i = k == 0 ? 0 : k - 1; i <= std::min(n - 1, k + 2); ++i) {
        cap[i] = std::min(cap[i], r.sdot2[i] * need * kAim);
        capped_lo = std::min(capped_lo, i);
        capped_hi = std::max(capped_hi, i);
      }
    }
    if (!slowed) break;
    if (round + 1 == kRepairRounds) {
      // Still over somewhere: slow the whole run uniformly (s̈ and ṡ² scale alike, ṡ by the root).
      for (double& x : r.sdot2) x *= worst * kAim;
      break;
    }
  }
  times(r, t0);
  return r;
}

Joints run_at(const Run& r, double t, Joints* velocity, Joints* acceleration) {
  const std::size_t n = r.q.size();
  t = std::clamp(t, r.t.front(), r.t.back());
  std::size_t k = static_cast<std::size_t>(std::upper_bound(r.t.begin(), r.t.end(), t) - r.t.begin());
  k = k == 0 ? 0 : std::min(k - 1, n - 2);
  const double h = r.s[k + 1] - r.s[k];
  const double u = (r.sdot2[k + 1] - r.sdot2[k]) / (2.0 * h);
  const double tau = t - r.t[k];
  const double v0 = std::sqrt(r.sdot2[k]);
  const double s = std::clamp(r.s[k] + v0 * tau + 0.5 * u * tau * tau, r.s[k], r.s[k + 1]);
  const double sdot = std::sqrt(std::max(0.0, r.sdot2[k] + 2.0 * u * (s - r.s[k])));
  Joints d1, d2;
  const Joints q = run_spline(r, k, s, &d1, &d2);
  for (std::size_t j = 0; j < kAxes; ++j) {
    if (velocity) (*velocity)[j] = d1[j] * sdot;
    if (acceleration) (*acceleration)[j] = d1[j] * u + d2[j] * sdot * sdot;
  }
  return q;
}

}  // namespace mortar::execute::internal
