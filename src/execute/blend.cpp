// Blends at the via points of a chain of checked pieces: the corner is cut from where the TCP
// comes within the blend radius of the via point to where it is that far past it, by a cubic
// Hermite curve in joint space tangent to both pieces, shaped as the parabolic blend (the curve
// the arm follows when it slows the first piece's motion and starts the second's at once, at
// constant rates); the curve's every configuration is checked, its TCP stays within the radius
// of the via point (where the exported C_DIS / zone / r says the controller may leave the
// path), and a blend that collides or strays is tried smaller, then given up for an exact stop.
#include "blend.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace mortar::execute::internal {

namespace {

using robot::Joints;
constexpr std::size_t kAxes = static_cast<std::size_t>(robot::kAxes);
// A blend takes at most this share of the straight TCP distance of either piece it joins (KRL,
// RAPID and URScript cap theirs at half a segment).
constexpr double kMaxShare = 0.45;
constexpr int kMaxRefine = 8;
// How far past the blend radius the curve's TCP may stray (the ends sit on the sphere, a knot of
// a piece a step inside it).
constexpr double kStray = 0.02;

double norm(const Joints& a) {
  double d = 0;
  for (double x : a) d += x * x;
  return std::sqrt(d);
}

Joints minus(const Joints& a, const Joints& b) {
  Joints d{};
  for (std::size_t j = 0; j < kAxes; ++j) d[j] = a[j] - b[j];
  return d;
}

// The unit direction of a path at knot k (central difference inside, one-sided at the ends).
Joints direction(const std::vector<Joints>& p, std::size_t k) {
  const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(p.size() - 1, k + 1);
  Joints d = minus(p[b], p[a]);
  const double n = norm(d);
  if (n > 0) for (double& x : d) x /= n;
  return d;
}

double max_step(const Joints& a, const Joints& b) {
  double d = 0;
  for (std::size_t j = 0; j < kAxes; ++j) d = std::max(d, std::abs(a[j] - b[j]));
  return d;
}

struct Cut {
  double radius = 0.0;             // 0: an exact stop
  std::size_t leave = 0;           // the knot of the first piece where the blend leaves it
  std::size_t join = 0;            // the knot of the second piece where it joins that
  std::vector<Joints> curve;       // the configurations in between (ends excluded)
};

class Blender {
 public:
  Blender(const ChainTools& tools) : tools_(tools) {}

  // The blend's configurations from qa (direction ta) past the via point qv to qb (tb), each
  // step ≤ check_angle per joint and ≤ check_step of TCP travel, all free (padded, nothing
  // allowed) and with the TCP within `radius` of `corner`; nullopt when one is not. The end
  // tangents are 2·|qv − qa|·ta and 2·|qb − qv|·tb: on straight pieces, the quadratic Bézier
  // with control point qv, whose joint acceleration along u is constant (the parabolic blend).
  // The curve chord's length instead, as before session 8, turns the corner in a tighter bend
  // the axes must take slower.
  std::optional<std::vector<Joints>> curve(const Joints& qa, const Joints& ta, const Joints& qv, const Joints& qb,
                                           const Joints& tb, const Vec3& corner, double radius) const {
    const double La = 2.0 * norm(minus(qv, qa)), Lb = 2.0 * norm(minus(qb, qv));
    auto at = [&](double u) {
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      Joints q{};
      for (std::size_t j = 0; j < kAxes; ++j) q[j] = h00 * qa[j] + h10 * ta[j] * La + h01 * qb[j] + h11 * tb[j] * Lb;
      return q;
    };
    const Settings& st = tools_.settings;
    int n = std::max(2, static_cast<int>(std::ceil(max_step(qa, qb) / st.check_angle)) + 1);
    std::vector<Joints> out;
    for (int round = 0; round < kMaxRefine; ++round) {
      out.clear();
      double worst_joint = 0, worst_tcp = 0;
      Joints prev = qa;
      Vec3 p_prev = tcp(qa);
      for (int k = 1; k <= n; ++k) {
        const Joints q = k == n ? qb : at(static_cast<double>(k) / n);
        const Vec3 p = tcp(q);
        worst_joint = std::max(worst_joint, max_step(prev, q));
        worst_tcp = std::max(worst_tcp, (p - p_prev).norm());
        prev = q;
        p_prev = p;
        if (k < n) out.push_back(q);
      }
      const double over = std::max(worst_joint / st.check_angle, worst_tcp / st.check_step);
      if (over <= 1.0) break;
      n = static_cast<int>(std::ceil(n * over * 1.05));
    }
    for (const Joints& q : out) {
      if ((tcp(q) - corner).norm() > radius * (1.0 + kStray)) return std::nullopt;
    }
    for (const Joints& q : out) {
      if (tools_.world.check(q, {}, /*padded=*/true)) return std::nullopt;
    }
    return out;
  }

  // The largest blend of Settings::blend_radii at the via point between `in` and `out` that is
  // free, the first piece usable from knot `from` on; an exact stop when none is. `in_leaves_stop`
  // (`out_reaches_stop`): that piece is the straight line out of (into) an exact stop, whose
  // first (last) Settings::straight_lead no blend may cut into.
  Cut cut(const Piece& in, std::size_t from, const Piece& out, bool in_leaves_stop, bool out_reaches_stop) const {
    Cut none;
    const Vec3 corner = tcp(in.path.back());
    const double len_in = (tcp(in.path.front()) - corner).norm(), len_out = (tcp(out.path.back()) - corner).norm();
    double room = kMaxShare * std::min(len_in, len_out);
    const double lead = tools_.settings.straight_lead;
    if (in_leaves_stop && in.cartesian) room = std::min(room, len_in - lead);
    if (out_reaches_stop && out.cartesian) room = std::min(room, len_out - lead);
    for (double r : tools_.settings.blend_radii) {
      if (r <= 0.0 || r > room) continue;
      // Where the TCP comes within r of the via point, and where it leaves that sphere again.
      std::optional<std::size_t> leave, join;
      for (std::size_t k = in.path.size() - 1; k-- > from;) {
        if ((tcp(in.path[k]) - corner).norm() >= r) {
          leave = k;
          break;
        }
      }
      for (std::size_t k = 1; k + 1 < out.path.size(); ++k) {
        if ((tcp(out.path[k]) - corner).norm() >= r) {
          join = k;
          break;
        }
      }
      if (!leave || !join || *leave <= from) continue;
      auto c = curve(in.path[*leave], direction(in.path, *leave), in.path.back(), out.path[*join],
                     direction(out.path, *join), corner, r);
      if (!c) continue;
      return Cut{r, *leave, *join, std::move(*c)};
    }
    return none;
  }

  Vec3 tcp(const Joints& q) const { return tools_.arm.tcp_pose(q).translation(); }

 private:
  const ChainTools& tools_;
};

// The knots of a run, skipping a knot equal to the one before; returns the index of `q`.
std::size_t push(std::vector<Joints>& knots, const Joints& q) {
  if (knots.empty() || max_step(knots.back(), q) > 1e-12) knots.push_back(q);
  return knots.size() - 1;
}

}  // namespace

double add_chain(std::vector<Piece> chain, const ChainTools& tools, Trajectory& out, double t0) {
  if (chain.empty()) return t0;
  const Blender blender(tools);
  std::vector<Cut> cuts(chain.size() - 1);
  std::size_t from = 0;
  for (std::size_t i = 0; i + 1 < chain.size(); ++i) {
    cuts[i] = blender.cut(chain[i], from, chain[i + 1], i == 0, i + 2 == chain.size());
    from = cuts[i].radius > 0.0 ? cuts[i].join : 0;
  }
  // Runs: from rest to rest, split at every via point that became an exact stop.
  double t = t0;
  std::size_t first_piece = 0;
  while (first_piece < chain.size()) {
    std::size_t last_piece = first_piece;
    while (last_piece + 1 < chain.size() && cuts[last_piece].radius > 0.0) ++last_piece;
    std::vector<Joints> knots;
    std::vector<std::size_t> ends;  // each piece's last knot in the run (a blend's middle)
    for (std::size_t i = first_piece; i <= last_piece; ++i) {
      const std::vector<Joints>& p = chain[i].path;
      const std::size_t begin = i > first_piece ? cuts[i - 1].join : 0;
      const std::size_t end = i < last_piece ? cuts[i].leave : p.size() - 1;
      for (std::size_t k = begin; k <= end; ++k) push(knots, p[k]);
      if (i < last_piece) {
        const auto& curve = cuts[i].curve;
        std::size_t mid = knots.size() - 1;
        for (std::size_t k = 0; k < curve.size(); ++k) {
          const std::size_t at = push(knots, curve[k]);
          if (k == curve.size() / 2) mid = at;
        }
        ends.push_back(mid);
      } else {
        ends.push_back(knots.size() - 1);
      }
    }
    // Reduced-speed zones: caps on the knots whose TCP is inside one, and their neighbours.
    std::vector<Vec3> tcp;
    std::vector<TcpCap> caps;
    std::vector<std::pair<double, const scene::Zone*>> knot_cap(knots.size(), {0.0, nullptr});
    bool any_zone = false;
    for (const auto& z : tools.zones) any_zone = any_zone || !z.keep_out();
    if (any_zone) {
      tcp.reserve(knots.size());
      for (const Joints& q : knots) tcp.push_back(blender.tcp(q));
      for (const scene::Zone& z : tools.zones) {
        if (z.keep_out()) continue;
        for (std::size_t k = 0; k < knots.size(); ++k) {
          if (!z.contains(tcp[k])) continue;
          const std::size_t a = k == 0 ? 0 : k - 1, b = std::min(knots.size() - 1, k + 1);
          caps.push_back({a, b, z.max_tcp_speed});
          for (std::size_t i = a; i <= b; ++i) {
            if (!knot_cap[i].second || z.max_tcp_speed < knot_cap[i].first) knot_cap[i] = {z.max_tcp_speed, &z};
          }
        }
      }
    }
    const int run_index = static_cast<int>(out.runs.size());
    std::vector<std::size_t> kept;
    if (knots.size() >= 2) {
      out.runs.push_back(time_run(knots, tools.limits, t, tcp, caps, &kept));
    }
    const Run* run = knots.size() >= 2 ? &out.runs.back() : nullptr;
    std::size_t begin = 0;
    for (std::size_t i = first_piece; i <= last_piece; ++i) {
      const std::size_t end = ends[i - first_piece];
      Segment s;
      const Piece& p = chain[i];
      s.kind = p.kind;
      s.placement = p.placement;
      s.object = p.object;
      s.gripper_closed = p.closed;
      s.cartesian = p.cartesian;
      s.target = p.path.back();
      s.blend = i < last_piece ? cuts[i].radius : 0.0;
      if (run) {
        s.run = run_index;
        const std::size_t a = kept[begin], b = kept[end];
        s.start = run->t[a];
        s.duration = run->t[b] - run->t[a];
        s.path.assign(run->q.begin() + static_cast<std::ptrdiff_t>(a), run->q.begin() + static_cast<std::ptrdiff_t>(b) + 1);
      } else {
        s.start = t;
        s.path = {knots.empty() ? p.path.back() : knots.back()};
        s.path.push_back(s.path.back());
      }
      for (std::size_t k = begin; k <= end && k < knot_cap.size(); ++k) {
        if (knot_cap[k].second && (s.max_tcp_speed == 0.0 || knot_cap[k].first < s.max_tcp_speed)) {
          s.max_tcp_speed = knot_cap[k].first;
          s.zone = knot_cap[k].second->name;
        }
      }
      out.segments.push_back(std::move(s));
      begin = end;
    }
    if (run) t = run->t.back();
    first_piece = last_piece + 1;
  }
  return t;
}

}  // namespace mortar::execute::internal
