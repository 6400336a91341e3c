// ARC: objects along an arc of a circle, each turned tangent to it. Two neighbours of length L
// and width W whose centres are θ apart on a circle of radius R leave a wedge-shaped joint:
// 2((R − W/2)·sin(θ/2) − (L/2)·cos(θ/2)) at the inside face, 2W·sin(θ/2) more at the outside
// face. A wall keeps the inside at least kMinJoint and the outside at most kMaxJoint (the
// schema's joint limit); a row keeps its clear gap at the inside corners.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "lay.hpp"
#include "supply.hpp"
#include "surface.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

constexpr double kMinJoint = 0.0005;  // [m] least joint at the inside face of a curved wall (touching)
constexpr double kMaxJoint = 0.012;  // [m] the schema's joint limit, on the outside face
constexpr double kEps = 1e-9;

// The objects' shape and the joint rule the arc keeps.
struct ArcRule {
  double L, W;          // [m] along the curve, across it
  double inside_min;    // [m] least joint (clear gap) at the inside face
  double outside_max;   // [m] most joint at the outside face (infinite for a row)
  std::optional<double> centre;  // [m] stated joint at mid-thickness, wall only

  double joint(double R, double theta, double v) const {  // joint at radius R + v
    return 2 * ((R + v) * std::sin(theta / 2) - L / 2 * std::cos(theta / 2));
  }
  double inside(double R, double theta) const { return joint(R, theta, -W / 2); }
  double outside(double R, double theta) const { return joint(R, theta, W / 2); }
  // The angle between neighbours whose joint at radius R + v is g.
  std::optional<double> theta_for(double R, double v, double g) const {
    const double A = R + v, B = L / 2, hyp = std::hypot(A, B);
    if (A <= 0 || g / 2 > hyp) return std::nullopt;
    return 2 * (std::atan2(B, A) + std::asin(g / 2 / hyp));
  }
  // The radius at which neighbours θ apart leave a joint g at radius R + v.
  double radius_for(double theta, double v, double g) const {
    return (g / 2 + L / 2 * std::cos(theta / 2)) / std::sin(theta / 2) - v;
  }
  bool holds(double R, double theta) const {
    return inside(R, theta) >= inside_min - 1e-6 && outside(R, theta) <= outside_max + 1e-6;
  }
  // The radius a count over an angle is laid at: the stated joint, else the tightest.
  double radius_of(double theta) const {
    return centre ? radius_for(theta, 0.0, *centre) : radius_for(theta, -W / 2, inside_min);
  }
};

struct ArcShape {
  int count;
  double radius, theta;  // [m], [rad] between neighbours' centres
};

std::string deg_text(double rad) {
  const double d = rad * 180.0 / kPi;
  char buf[32];
  std::snprintf(buf, sizeof buf, std::abs(d - std::round(d)) < 0.05 ? "%.0f°" : "%.1f°", d);
  return buf;
}

std::string mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, m < 0.0095 ? "%.1f mm" : "%.0f mm", m * 1000);
  return buf;
}

// The smallest count whose joints can keep the rule over `span` (any radius), or 0.
int least_count(const ArcRule& r, double span) {
  for (int n = 1; n <= 10000; ++n) {
    if (r.inside_min + 2 * r.W * std::sin(span / n / 2) <= r.outside_max + 1e-9) return n;
  }
  return 0;
}

// What would work at `span` instead: the radius nearest `want` at which some count keeps the
// rule, and that count.
std::string nearest_fit(const ArcRule& r, double span, double want, const std::string& type) {
  const int first = least_count(r, span);
  if (first == 0) return "";
  double best_R = 0, best_d = std::numeric_limits<double>::infinity();
  int best_n = 0;
  for (int n = first; n <= first + 2000; ++n) {
    const double th = span / n;
    const double lo = r.radius_for(th, -r.W / 2, r.inside_min);
    const double hi = std::isinf(r.outside_max) ? lo + 1e6 : r.radius_for(th, r.W / 2, r.outside_max);
    if (hi < lo) continue;
    const double R = std::clamp(want, lo, hi);
    if (std::abs(R - want) < best_d) best_d = std::abs(R - want), best_R = R, best_n = n;
  }
  return " A radius of " + metres(best_R) + " takes " + count_of(best_n, type) + " with joints within the limit.";
}

// Count, radius and the angle between neighbours from what was said, or the refusal.
Expected<ArcShape> arc_shape(const primitives::Arc& a, const ArcRule& r, const std::string& type) {
  const std::optional<double> span = a.angle_deg ? std::optional<double>(*a.angle_deg * kPi / 180.0) : std::nullopt;
  const std::string what = a.wall ? "joints of " : "gaps of ";
  auto too_wide = [&](double R, double th) {
    const double out = r.outside(R, th);
    return Error(ErrorCode::kInfeasible,
                 "A curved wall of " + count_of(a.count > 0 ? a.count : static_cast<int>(std::lround(*span / th)), type) +
                     " at a radius of " + metres(R) + (span ? " turning " + deg_text(*span) : "") + " leaves " + what +
                     mm(out) + " on the outside face; joints may be at most " + mm(r.outside_max) + ".");
  };
  ArcShape s{a.count, 0.0, 0.0};
  if (a.radius_m && *a.radius_m <= r.W / 2 + kEps) {
    return Error(ErrorCode::kInfeasible, "A radius of " + metres(*a.radius_m) + " is smaller than half the width of a " +
                                             type + " (" + metres(r.W) + "). Ask for a larger radius.");
  }
  if (span && a.count > 0 && a.radius_m) {  // all three said: check them
    s.radius = *a.radius_m;
    s.theta = *span / a.count;
    if (r.inside(s.radius, s.theta) < r.inside_min - 1e-6) {
      const int most = static_cast<int>(std::floor(*span / *r.theta_for(s.radius, -r.W / 2, r.inside_min) + 1e-9));
      return Error(ErrorCode::kInfeasible, count_of(a.count, type) + " do not fit on an arc of radius " + metres(s.radius) +
                                               " turning " + deg_text(*span) + ": they would overlap at the inside face. Ask for at most " +
                                               std::to_string(std::max(most, 1)) + ", or a larger radius.");
    }
  } else if (span && a.count > 0) {
    s.theta = *span / a.count;
    s.radius = r.radius_of(s.theta);
  } else if (span && a.radius_m) {
    s.radius = *a.radius_m;
    const auto tight = r.theta_for(s.radius, -r.W / 2, r.inside_min);
    if (!tight) return Error(ErrorCode::kInfeasible, "No " + type + " fits on an arc of radius " + metres(s.radius) + ".");
    int n = static_cast<int>(std::floor(*span / *tight + 1e-9));
    if (r.centre) {  // the count whose joint at mid-thickness is nearest the stated one
      if (const auto at = r.theta_for(s.radius, 0.0, *r.centre)) n = std::max(1, static_cast<int>(std::lround(*span / *at)));
      n = std::min(n, static_cast<int>(std::floor(*span / *tight + 1e-9)));
    }
    if (n < 1) {
      return Error(ErrorCode::kInfeasible, "Not even one " + type + " fits on an arc of radius " + metres(s.radius) +
                                               " turning " + deg_text(*span) + ". Ask for a larger angle or radius.");
    }
    s.count = n;
    s.theta = *span / n;
  } else if (a.count > 0 && a.radius_m) {
    s.radius = *a.radius_m;
    const auto th = r.centre ? r.theta_for(s.radius, 0.0, *r.centre) : r.theta_for(s.radius, -r.W / 2, r.inside_min);
    if (!th) return Error(ErrorCode::kInfeasible, "No " + type + " fits on an arc of radius " + metres(s.radius) + ".");
    s.theta = *th;
    if (a.count * s.theta > 2 * kPi + 1e-6) {
      const int most = static_cast<int>(std::floor(2 * kPi / s.theta + 1e-9));
      return Error(ErrorCode::kInfeasible, count_of(a.count, type) + " on a radius of " + metres(s.radius) +
                                               " would go round more than a full circle: at most " + std::to_string(most) +
                                               " fit. Ask for fewer, or a larger radius.");
    }
  } else {
    return Error(ErrorCode::kInfeasible, "Say two of these for the arc: how many objects, its radius, and its angle "
                                         "(a quarter circle, a half circle, a full ring).");
  }
  if (s.count < 1 || s.theta <= 0) return Error(ErrorCode::kInfeasible, "Say how many objects the arc has.");
  if (r.outside(s.radius, s.theta) > r.outside_max + 1e-6) {
    const double turn = span ? *span : s.count * s.theta;
    const int least = least_count(r, turn);
    Error e = too_wide(s.radius, s.theta);
    std::string fix = a.radius_m ? nearest_fit(r, turn, s.radius, type)
                                 : (least > 0 ? " Use at least " + count_of(least, type) + " (at a radius of " +
                                                    metres(r.radius_of(turn / least)) + ")." : "");
    return Error(ErrorCode::kInfeasible, e.message() + fix);
  }
  return s;
}

// The arc's pattern: slots tangent to the circle, courses bottom first, footprint centred.
Pattern arc_pattern(const primitives::Arc& a, const ArcShape& s, const Vec3& size, bool ring) {
  const double mid = a.opens == "forward" ? -kPi / 2 : a.opens == "left" ? 0.0 : a.opens == "right" ? kPi : kPi / 2;
  const bool running = a.bond == primitives::Bond::kRunning && a.layers > 1;
  std::vector<Slot> slots;
  for (int k = 0; k < a.layers; ++k) {
    const bool shifted = running && k % 2 == 1;
    // Off a ring, a shifted course has one object fewer so neither end hangs over.
    const int n = shifted && !ring ? s.count - 1 : s.count;
    for (int i = 0; i < n; ++i) {
      const double phi = mid - s.count * s.theta / 2 + (i + 0.5) * s.theta + (shifted ? s.theta / 2 : 0.0);
      slots.push_back({s.radius * std::cos(phi), s.radius * std::sin(phi), phi + kPi / 2, k * size.z()});
    }
  }
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18;
  for (const auto& sl : slots) {
    for (int sx : {-1, 1}) {
      for (int sy : {-1, 1}) {
        const double lx = sx * size.x() / 2, ly = sy * size.y() / 2;
        const double px = sl.x + lx * std::cos(sl.yaw) - ly * std::sin(sl.yaw);
        const double py = sl.y + lx * std::sin(sl.yaw) + ly * std::cos(sl.yaw);
        x0 = std::min(x0, px), x1 = std::max(x1, px), y0 = std::min(y0, py), y1 = std::max(y1, py);
      }
    }
  }
  Pattern p;
  p.ext_x = x1 - x0;
  p.ext_y = y1 - y0;
  for (auto& sl : slots) {
    sl.x -= (x0 + x1) / 2;
    sl.y -= (y0 + y1) / 2;
  }
  p.slots = std::move(slots);
  return p;
}

}  // namespace

Expected<Applied> expand(const Layout& layout_in, const primitives::Arc& a, const scene::Scene& scene) {
  auto target = target_of(scene, a.target);
  if (!target) return target.error();
  const std::string what = a.wall ? "a curved wall" : "an arc";
  auto probe = choose_objects(layout_in, scene, first_only(a), 1, what);
  if (!probe) return probe.error();
  const Vec3 probe_size = max_size(probe->objects);
  const std::string type = kind_of(probe->objects);
  ArcRule rule{probe_size.x(), probe_size.y(), a.wall ? kMinJoint : a.gap,
               a.wall ? kMaxJoint : std::numeric_limits<double>::infinity(), a.wall ? a.joint_gap : std::nullopt};
  auto shape = arc_shape(a, rule, type);
  if (!shape) return Error(shape.error().code(), shape.error().message()).about(a.target);
  const bool ring = a.angle_deg && *a.angle_deg >= 360.0 - 1e-6;
  const bool running = a.bond == primitives::Bond::kRunning && a.layers > 1;
  const int n = shape->count * a.layers - (running && !ring ? a.layers / 2 : 0);
  auto chosen = choose_objects(layout_in, scene, a, n, what + " of " + std::to_string(n));
  if (!chosen) return chosen.error();
  const auto& objs = chosen->objects;
  const Layout layout = without_placements_of(layout_in, objs);
  const Vec3 size = max_size(objs);
  const Pattern p = arc_pattern(a, *shape, size, ring);
  const double turned = shape->count * shape->theta;
  std::string summary = (ring ? "a ring" : a.wall ? "a curved wall" : "an arc") + std::string(" of ") + count_of(n, type);
  if (a.layers > 1) summary += " in " + std::to_string(a.layers) + " courses";
  summary += " on " + a.target + ", radius " + metres(shape->radius);
  if (!ring) summary += ", turning " + deg_text(turned);
  if (a.wall) {
    summary += ", joints " + mm(std::max(0.0, rule.inside(shape->radius, shape->theta))) + " inside to " +
               mm(rule.outside(shape->radius, shape->theta)) + " outside";
  }
  const Surface s = top_surface(**target);
  const std::string too_big = std::string(ring ? "The ring" : "The arc") + " does not fit on " + a.target + ": it needs " +
                              metres(p.ext_x) + " by " + metres(p.ext_y) + ", and " + a.target + " is only " +
                              metres(2 * s.half_x) + " by " + metres(2 * s.half_y) + ". Ask for a smaller radius or angle.";
  return lay(layout, scene, a, objs, {{p, ""}}, {"ARC", chosen->source, a.target, summary}, too_big);
}

}  // namespace mortar::plan::internal
