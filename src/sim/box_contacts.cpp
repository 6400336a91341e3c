#include "box_contacts.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace mortar::sim::internal {

namespace {

mjfCollision mujoco_box_box = nullptr;

constexpr double kParallel = 0.9995;  // |cos| between face normals taken as parallel (about 1.8°)

struct Box {
  Eigen::Vector3d p;                 // centre [m]
  std::array<Eigen::Vector3d, 3> a;  // axes (columns of the rotation)
  Eigen::Vector3d h;                 // half-sizes [m]
};

Box box_of(const mjModel* m, const mjData* d, int g) {
  Box b;
  const mjtNum *p = d->geom_xpos + 3 * g, *R = d->geom_xmat + 9 * g, *h = m->geom_size + 3 * g;
  b.p = Eigen::Vector3d(p[0], p[1], p[2]);
  for (int i = 0; i < 3; ++i) b.a[static_cast<std::size_t>(i)] = Eigen::Vector3d(R[i], R[3 + i], R[6 + i]);
  b.h = Eigen::Vector3d(h[0], h[1], h[2]);
  return b;
}

double reach(const Eigen::Vector3d& n, const Box& b) {
  double r = 0.0;
  for (int i = 0; i < 3; ++i) r += std::abs(n.dot(b.a[static_cast<std::size_t>(i)])) * b.h[i];
  return r;
}

double overlap(const Eigen::Vector3d& n, const Box& b1, const Box& b2) {
  return reach(n, b1) + reach(n, b2) - std::abs((b2.p - b1.p).dot(n));
}

// Clips a convex polygon (2-D) to |x| <= hx, |y| <= hy (Sutherland–Hodgman).
std::vector<Eigen::Vector2d> clip_to_rect(std::vector<Eigen::Vector2d> poly, double hx, double hy) {
  const std::array<std::pair<Eigen::Vector2d, double>, 4> planes = {
      {{Eigen::Vector2d(1, 0), hx}, {Eigen::Vector2d(-1, 0), hx}, {Eigen::Vector2d(0, 1), hy}, {Eigen::Vector2d(0, -1), hy}}};
  for (const auto& [n, off] : planes) {
    std::vector<Eigen::Vector2d> out;
    for (std::size_t i = 0; i < poly.size(); ++i) {
      const Eigen::Vector2d& a = poly[i];
      const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
      const double da = n.dot(a) - off, db = n.dot(b) - off;
      if (da <= 0) out.push_back(a);
      if ((da < 0 && db > 0) || (da > 0 && db < 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    poly = std::move(out);
    if (poly.empty()) break;
  }
  return poly;
}

// Face on face: the reference box's face with normal n (pointing at the other box) against the
// other box's face most nearly opposite. The contact points are the corners of the overlap of
// the two faces, each with its own depth (the other face may lean a little). Returns -1 when
// the boxes do not meet face on face this way (the caller falls back to MuJoCo's collider).
int face_on_face(const Box& ref, int k, const Eigen::Vector3d& n, const Box& inc, double margin, bool ref_is_first,
                 mjContact* con) {
  int j = -1;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(inc.a[static_cast<std::size_t>(i)].dot(n)) >= kParallel) j = i;
  }
  if (j < 0) return -1;
  const Eigen::Vector3d& bj = inc.a[static_cast<std::size_t>(j)];
  const double sj = bj.dot(n) > 0 ? -1.0 : 1.0;  // the incident face's normal points back at ref
  const Eigen::Vector3d c_inc = inc.p + sj * bj * inc.h[j];
  const Eigen::Vector3d m_inc = sj * bj;
  const std::size_t ku = static_cast<std::size_t>((k + 1) % 3), kv = static_cast<std::size_t>((k + 2) % 3);
  const Eigen::Vector3d &u = ref.a[ku], &v = ref.a[kv];
  const double top = n.dot(ref.p) + ref.h[k];  // the reference face along n
  // The incident face's corners in the reference face's (u, v) frame.
  const std::size_t ju = static_cast<std::size_t>((j + 1) % 3), jv = static_cast<std::size_t>((j + 2) % 3);
  std::vector<Eigen::Vector2d> poly;
  for (const auto& [su, sv] : std::array<std::pair<double, double>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
    const Eigen::Vector3d c = c_inc + su * inc.a[ju] * inc.h[static_cast<long>(ju)] + sv * inc.a[jv] * inc.h[static_cast<long>(jv)] - ref.p;
    poly.emplace_back(c.dot(u), c.dot(v));
  }
  poly = clip_to_rect(poly, ref.h[static_cast<long>(ku)], ref.h[static_cast<long>(kv)]);
  int count = 0;
  for (const auto& q : poly) {
    if (count == mjMAXCONPAIR) break;
    // Where the line through q along n meets the incident face, and how deep that lies.
    const Eigen::Vector3d o = ref.p + q.x() * u + q.y() * v;
    const double t = m_inc.dot(c_inc - o) / m_inc.dot(n);  // along n from o
    const double t_top = top - n.dot(ref.p);
    const double depth = t_top - t;
    if (-depth > margin) continue;
    mjContact& c = con[count++];
    c = mjContact{};
    c.dist = -depth;
    const Eigen::Vector3d pos = o + n * (t_top + t) / 2;
    const Eigen::Vector3d normal = ref_is_first ? n : Eigen::Vector3d(-n);
    for (int i = 0; i < 3; ++i) c.pos[i] = pos[i], c.frame[i] = normal[i];
  }
  return count;
}

int guarded_box_box(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const Box b1 = box_of(m, d, g1), b2 = box_of(m, d, g2);
  // The separating axis of least overlap among the six face normals.
  double least = std::numeric_limits<double>::infinity();
  int which = -1;
  for (int f = 0; f < 6; ++f) {
    const Eigen::Vector3d& n = (f < 3 ? b1 : b2).a[static_cast<std::size_t>(f % 3)];
    const double o = overlap(n, b1, b2);
    if (o < least) least = o, which = f;
  }
  if (least < -margin) return 0;
  const bool ref_is_first = which < 3;
  const Box& ref = ref_is_first ? b1 : b2;
  const Box& inc = ref_is_first ? b2 : b1;
  const int k = which % 3;
  Eigen::Vector3d n = ref.a[static_cast<std::size_t>(k)];
  if (n.dot(inc.p - ref.p) < 0) n = -n;
  const int found = face_on_face(ref, k, n, inc, margin, ref_is_first, con);
  if (found >= 0) return found;
  // Edge on face or edge on edge: MuJoCo's collider, without contacts deeper along their normal
  // than the boxes overlap there.
  const int raw = mujoco_box_box(m, d, con, g1, g2, margin);
  const double slack = 1e-6 * (b1.h.sum() + b2.h.sum()) + 1e-9;
  int kept = 0;
  for (int i = 0; i < raw; ++i) {
    const Eigen::Vector3d cn(con[i].frame[0], con[i].frame[1], con[i].frame[2]);
    if (-con[i].dist > std::max(0.0, overlap(cn, b1, b2)) + margin + slack) continue;
    if (kept != i) con[kept] = con[i];
    ++kept;
  }
  return kept;
}

}  // namespace

double overlap_along(const mjtNum* n, const mjtNum* p1, const mjtNum* R1, const mjtNum* h1, const mjtNum* p2,
                     const mjtNum* R2, const mjtNum* h2) {
  Box a, b;
  a.p = Eigen::Vector3d(p1[0], p1[1], p1[2]);
  b.p = Eigen::Vector3d(p2[0], p2[1], p2[2]);
  for (int i = 0; i < 3; ++i) {
    a.a[static_cast<std::size_t>(i)] = Eigen::Vector3d(R1[i], R1[3 + i], R1[6 + i]);
    b.a[static_cast<std::size_t>(i)] = Eigen::Vector3d(R2[i], R2[3 + i], R2[6 + i]);
  }
  a.h = Eigen::Vector3d(h1[0], h1[1], h1[2]);
  b.h = Eigen::Vector3d(h2[0], h2[1], h2[2]);
  return overlap(Eigen::Vector3d(n[0], n[1], n[2]), a, b);
}

void guard_box_contacts() {
  static std::once_flag once;
  std::call_once(once, [] {
    mujoco_box_box = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
    if (mujoco_box_box) mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = guarded_box_box;
  });
}

}  // namespace mortar::sim::internal
