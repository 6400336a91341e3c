// The FCL collision model: scene boxes and keep-out zones in a dynamic AABB tree, the robot's
// solids and the carried object queried against it one by one; then the arm against itself and
// the carried object against the arm, each pair first by bounding spheres (most pairs are far
// apart at most configurations, so the exact test runs for a few).
#include "mortar/execute/collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <fcl/narrowphase/collision_object.h>

#include "clearance_map.hpp"
#include "collision_mesh.hpp"
#include "joint_axes.hpp"
#include "mortar/robot/geometry_pairs.hpp"

namespace mortar::execute {

namespace {

using Object = fcl::CollisionObjectd;
using Kind = Contact::Obstacle;

constexpr double kMinBox = 0.002;  // [m] a shrunk box keeps at least this extent

// What an environment object is, stored as FCL user data.
struct Tag {
  Kind kind = Kind::kObject;
  int index = -1;  // scene object or zone index
};

Vec3 shrunk(const Vec3& size, double shrink) {
  return (size - Vec3::Constant(2 * shrink)).cwiseMax(Vec3::Constant(kMinBox));
}

std::unique_ptr<Object> make_shape(std::shared_ptr<fcl::CollisionGeometryd> shape, const Pose& X_W) {
  auto o = std::make_unique<Object>(std::move(shape));
  o->setTransform(X_W);
  o->computeAABB();
  return o;
}

std::unique_ptr<Object> make_box(const Vec3& size, const Pose& X_W) {
  return make_shape(std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z()), X_W);
}

// Radius of a sphere about the solid's centre that holds it, grown by pad [m].
double bounding_radius(const robot::Solid& s, double pad) {
  if (s.shape == robot::Solid::Shape::kBox) return s.size.norm() / 2.0 + pad;
  return s.length() / 2.0 + s.radius() + pad;
}

double distance(const Object* a, const Object* b) {
  fcl::DistanceRequestd request;
  fcl::DistanceResultd result;
  fcl::distance(a, b, request, result);
  return result.min_distance;
}

// Where a jaw's centre would stand fully closed (on the TCP axis), in its frame: with its
// fully open place, the ends of every place it takes.
Vec3 jaw_closed_centre(const robot::Solid& s) {
  return {0.0, s.X_LS.translation().y(), s.X_LS.translation().z()};
}

// Half the most a point of one solid of the pair can travel relative to the other between two
// checked samples, each joint between them turning at most `angle`: joint k moves a point by at
// most angle × its distance from axis k, which the chain's fixed offsets bound (an offset along
// the axis adds nothing) [m].
double relative_travel_half(const robot::RobotGeometry& g, const robot::SolidPair& p, double angle) {
  const auto& solids = g.solids();
  const robot::Solid* sa = &solids[p.a];
  const robot::Solid* sb = &solids[p.b];
  if (robot::body_of(sa->frame) > robot::body_of(sb->frame)) std::swap(sa, sb);
  const int lo = robot::body_of(sa->frame), hi = robot::body_of(sb->frame);
  const auto perp = [](const Vec3& v, const Vec3& axis) { return (v - axis * v.dot(axis)).norm(); };
  const auto axis_of = [&](int k) { return g.joints()[static_cast<std::size_t>(k - 1)].axis.normalized(); };
  const double rad = bounding_radius(*sb, 0.0);
  const auto travel_from = [&](Vec3 c) {  // b's centre in frame hi
    if (sb->frame == robot::kFlangeFrame) c = g.X_6F() * c;
    double R = c.norm() + rad;  // how far b reaches from the origin of frame k
    double travel = angle * (perp(c, axis_of(hi)) + rad);
    for (int k = hi - 1; k > lo; --k) {
      const Vec3 off = g.joints()[static_cast<std::size_t>(k)].origin;  // frame k+1's origin in frame k
      travel += angle * (perp(off, axis_of(k)) + R);
      R += off.norm();
    }
    return travel;
  };
  double travel = travel_from(sb->X_LS.translation());
  // A jaw stands anywhere from fully open to closed: the bound (convex in its centre) holds at
  // every opening when it holds at both ends.
  if (sb->jaw) travel = std::max(travel, travel_from(jaw_closed_centre(*sb)));
  return travel / 2.0;
}

bool collide(const Object* a, const Object* b) {
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  fcl::collide(a, b, request, result);
  return result.isCollision();
}

struct Query {
  const Object* self = nullptr;
  const std::vector<int>* allowed = nullptr;
  bool floor = true;  // check against the floor
  const Tag* hit = nullptr;
};

bool on_pair(Object* o1, Object* o2, void* data) {
  auto* q = static_cast<Query*>(data);
  const Object* other = o1 == q->self ? o2 : o1;
  const Tag* tag = static_cast<const Tag*>(other->getUserData());
  if (tag->kind == Kind::kFloor && !q->floor) return false;
  if (tag->kind == Kind::kObject && q->allowed &&
      std::find(q->allowed->begin(), q->allowed->end(), tag->index) != q->allowed->end()) {
    return false;
  }
  if (!collide(o1, o2)) return false;
  q->hit = tag;
  return true;  // stop at the first contact
}

// A box aligned with the world.
struct WorldBox {
  Vec3 lo, hi;
};

// The world-aligned box of a solid (unpadded) at pose X_W: a box's rotated half extents, a
// capsule's rotated half axis plus its radius.
WorldBox world_box(const robot::Solid& s, const Pose& X_W) {
  const Eigen::Matrix3d A = X_W.linear().cwiseAbs();
  const Vec3 half = s.shape == robot::Solid::Shape::kBox
                        ? Vec3(A * (s.size / 2.0))
                        : Vec3(A.col(2) * (s.length() / 2.0) + Vec3::Constant(s.radius()));
  return {X_W.translation() - half, X_W.translation() + half};
}

WorldBox world_box(const Vec3& size, const Pose& X_W) {
  const Vec3 half = X_W.linear().cwiseAbs() * (size / 2.0);
  return {X_W.translation() - half, X_W.translation() + half};
}

// The distance between two world-aligned boxes: no less than that between anything inside them.
double box_distance(const WorldBox& a, const Vec3& lo, const Vec3& hi) {
  const Vec3 gap = (lo - a.hi).cwiseMax(a.lo - hi).cwiseMax(Vec3::Zero());
  return gap.norm();
}

// How far any point of a rigid body can have moved from pose A to pose B, the body within
// `reach` of its origin: the origin's travel plus the chord its farthest point sweeps, turning
// by the angle θ between the two rotations (|R_B·v − R_A·v| ≤ 2 sin(θ/2)·|v|, and
// 4 sin²(θ/2) = 3 − trace(R_B·R_Aᵀ)).
double displacement(const Pose& A, const Pose& B, double reach) {
  const double trace = (B.linear().array() * A.linear().array()).sum();
  return (B.translation() - A.translation()).norm() + reach * std::sqrt(std::max(0.0, 3.0 - trace));
}

// The nearest obstacle box to a solid's box, among those within the probe around it.
struct NearQuery {
  const Object* probe = nullptr;
  WorldBox box;
  bool floor = true;
  double nearest = std::numeric_limits<double>::infinity();
  double enough = 0.0;  // give up once an obstacle is this near
};

bool on_near(Object* o1, Object* o2, void* data) {
  auto* q = static_cast<NearQuery*>(data);
  const Object* other = o1 == q->probe ? o2 : o1;
  const Tag* tag = static_cast<const Tag*>(other->getUserData());
  if (tag->kind == Kind::kFloor && !q->floor) return false;
  const auto& bv = other->getAABB();
  q->nearest = std::min(q->nearest, box_distance(q->box, bv.min_, bv.max_));
  return q->nearest <= q->enough;
}

// "the forearm" → "the arm's forearm"; the tool's parts keep their own names.
std::string as_obstacle(const robot::Solid& s) {
  if (s.gripper) return s.part;
  const std::string bare = s.part.rfind("the ", 0) == 0 ? s.part.substr(4) : s.part;
  return "the arm's " + bare;
}

}  // namespace

std::string contact_words(const Contact& c) {
  return c.what + (c.kind == Kind::kZone ? " would enter " : " would hit ") + c.obstacle;
}

std::string contact_advice(const Contact& c) {
  switch (c.kind) {
    case Kind::kObject: return " Move " + c.obstacle + " out of the way, or change the arrangement.";
    case Kind::kFloor: return " Move the arrangement up, or change it.";
    case Kind::kZone: return " Change the arrangement, or the zone in the scene file, so that the arm can stay out of it.";
    case Kind::kRobot: return " Change the arrangement so that the arm need not fold onto itself.";
  }
  return "";
}

namespace {
// How far around a solid's box a fresh bound looks for obstacles (the bound is at most this) [m].
// A larger probe keeps its bound for longer but meets more boxes per probe: in the 1,000-brick
// cell 0.10 m was about 8 % faster than 0.15 m, and 0.25 m about 30 % slower (BENCHMARKS.md).
constexpr double kBoundProbe = 0.10;
// The clearance map (clearance_map.hpp): its cubes' side and the most a bound from it says [m].
// A solid whose map bound is below the probe's reach takes the probe instead.
constexpr double kMapCell = 0.04;
constexpr double kMapCap = 0.40;
// What a bound must exceed the needed clearance by, for rounding [m].
constexpr double kBoundSlack = 1e-6;
// The certificates' running travel starts again from 0 beyond this [rad] (see certify()).
constexpr double kTravelRebase = 64.0;
}  // namespace

struct CollisionWorld::Impl {
  std::vector<Tag> tags;  // stable storage for FCL user data: objects, then zones, then the floor
  std::vector<std::unique_ptr<Object>> env;
  std::vector<std::unique_ptr<Object>> zones;
  std::unique_ptr<Object> floor;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::vector<std::unique_ptr<Object>> robot;  // one per geometry solid
  // Each solid's pose in its frame: the geometry's, but a jaw's where the opening puts it.
  std::vector<Pose> X_LS;
  double jaw_opening = 0.0;  // [m] the jaws' inner faces from the TCP axis
  std::vector<std::unique_ptr<Object>> robot_padded;  // the same, grown by the margin
  std::vector<double> radius, radius_padded;  // bounding spheres of the solids
  std::vector<robot::SolidPair> self;  // the pairs the self-collision check tests
  std::vector<double> self_pad;         // their clearance in padded checks [m]
  // The last distance measured between each self pair, and b's pose in a's frame then: b has
  // since moved relative to a by at most displacement(), so the pair is still at least that much
  // less apart. Only the joints between the two move them relative to each other, so a bound
  // holds across cell changes.
  struct PairBound {
    bool valid = false;
    Pose X_ab = Pose::Identity();
    double distance = 0.0;
  };
  std::vector<PairBound> self_bounds;
  std::vector<std::size_t> carried_vs;  // solids the carried object may hit (moving relative to it)
  std::optional<std::size_t> carried_stuck;  // a tool solid the carried object overlaps as held
  std::unique_ptr<Object> carried, carried_padded;
  double carried_radius = 0, carried_radius_padded = 0;
  Pose X_TO = Pose::Identity();
  double shrink = 0;
  double margin = 0;

  // Clearance bounds, one per robot solid and one (last) for the carried object: at pose X the
  // solid was at least `clear` from every obstacle box (the allowed ones and the floor under the
  // base included, which only makes the bound smaller).
  struct Bound {
    bool valid = false;
    Pose X = Pose::Identity();
    double clear = 0.0;
  };
  bool bounds_on = true;
  std::vector<Bound> bounds;
  std::vector<double> pad_reach;  // how far a padded solid reaches beyond the unpadded one [m]
  double carried_pad_reach = 0.0;
  // Per-item certificates: at q[k] item k was answered with a lower bound on a distance
  // (`lower[k]`, −∞ where the exact test answered without one). The items: per robot solid
  // against the cell, the carried object against the cell, per self pair, the carried object
  // against each solid. Turning joint j by Δ moves any point of an item by at most
  // reach_j·|Δ| (its farthest distance from axis j over all configurations), so at a
  // configuration within these bounds of q[k], item k is still clear and nothing of it need be
  // computed, not even its poses; when every item is, not even the FK.
  struct Certificate {
    std::vector<char> valid;
    std::vector<robot::Joints> q;
    std::vector<double> lower;
    // What the item's motion since q[k] must stay below, unpadded and padded (−∞: no certificate).
    std::vector<double> budget, budget_padded;
    // The running bound: item k moves by at most its largest reach times the joints' total
    // change, so after the motion from q[k] was last summed joint by joint (or q[k] set), it
    // keeps holding while the joints' total travel since stays below what is left of the budget
    // over that reach. `wake` is the travel where that ends, per budget (−∞: sum it now); only
    // then is the motion from q[k] summed joint by joint again.
    std::vector<double> wake, wake_padded;
    std::vector<double> reach_max;
    // Per item, what the joint-by-joint sum charges each joint: the item's reach, or where less
    // its reach at q[k] (joint_axes.hpp).
    std::vector<std::array<double, robot::kAxes>> reach;
    double travel = 0.0;  // the joints' total change over the configurations asked [rad]
    robot::Joints last{};
    std::vector<char> holds;  // scratch of check(): item k's certificate holds at this q
    std::vector<std::size_t> lapsed;  // scratch of certify(): the items the running bound left
  } cert;
  std::vector<char> posed;  // scratch of check(): solid i's collision object is at this q
  using Reach = std::array<double, robot::kAxes>;
  std::vector<Reach> item_reach;  // per item, as `lower` is laid out
  std::vector<double> item_need, item_need_padded;
  std::size_t n_solids = 0;
  std::size_t load_env() const { return n_solids; }
  std::size_t self_item(std::size_t k) const { return n_solids + 1 + k; }
  std::size_t load_vs(std::size_t i) const { return n_solids + 1 + self.size() + i; }
  void load_reach(const robot::RobotGeometry& g, const Pose& X_FO, double reach);
  // Marks in cert.holds the items whose certificate holds at q; true when all needed do.
  bool certify(const robot::Joints& q, bool padded, bool load);
  // `local`: the item's reach from each axis at q (local_reach()), where known.
  void set_item(std::size_t k, const robot::Joints& q, double lower, const Reach* local = nullptr) {
    if (!bounds_on) return;
    Reach& r = cert.reach[k];
    r = item_reach[k];
    if (local) {
      for (std::size_t j = 0; j < r.size(); ++j) r[j] = std::min(r[j], (*local)[j]);
    }
    cert.reach_max[k] = *std::max_element(r.begin(), r.end());
    cert.valid[k] = 1;
    cert.q[k] = q;
    cert.lower[k] = lower;
    cert.budget[k] = lower - item_need[k] - kBoundSlack;
    cert.budget_padded[k] = lower - item_need_padded[k] - kBoundSlack;
    set_wake(k, 0.0);
  }
  // Item k has moved at most `moved` from q[k] at the present travel.
  void set_wake(std::size_t k, double moved) {
    const auto wake_for = [&](double budget) {
      if (!(moved < budget)) return -std::numeric_limits<double>::infinity();
      if (cert.reach_max[k] <= 0.0) return std::numeric_limits<double>::infinity();
      return cert.travel + (budget - moved) / cert.reach_max[k];
    };
    cert.wake[k] = wake_for(cert.budget[k]);
    cert.wake_padded[k] = wake_for(cert.budget_padded[k]);
  }
  // Every item's certificate charges its reach over all configurations (a certificate's own
  // reach at its q is at most that, so a valid one still holds only where it did).
  void refresh_reach_max() {
    cert.reach_max.resize(item_reach.size());
    cert.reach = item_reach;
    for (std::size_t k = 0; k < item_reach.size(); ++k) {
      cert.reach_max[k] = *std::max_element(item_reach[k].begin(), item_reach[k].end());
    }
  }
  std::array<Vec3, robot::kAxes> joint_axes{};  // each joint's unit axis in its own frame
  void drop_item(std::size_t k) {
    cert.valid[k] = 0;
    cert.budget[k] = cert.budget_padded[k] = -std::numeric_limits<double>::infinity();
    cert.wake[k] = cert.wake_padded[k] = -std::numeric_limits<double>::infinity();
  }

  std::shared_ptr<fcl::Boxd> probe_box = std::make_shared<fcl::Boxd>(1.0, 1.0, 1.0);
  Object probe{probe_box};
  // Lower bounds on every obstacle's distance but the floor's (which is a plane: the caller
  // takes it from the box's height), built where the solids go; null until the first query.
  std::unique_ptr<internal::ClearanceMap> map;
  internal::AlignedBox map_extent{};
  double floor_top = 0.0;  // the floor's top face [m]
  std::size_t map_answers = 0;  // fresh bounds the map gave
  // The obstacles' boxes within `region` (not the floor), for the map.
  void gather(const internal::AlignedBox& region, std::vector<internal::AlignedBox>& out);
  internal::ClearanceMap& clearance_map() {
    if (!map) {
      map = std::make_unique<internal::ClearanceMap>(
          map_extent, kMapCell, kMapCap,
          [this](const internal::AlignedBox& r, std::vector<internal::AlignedBox>& out) { gather(r, out); });
    }
    return *map;
  }
  // An obstacle joined the tree: the map's built blocks near it learn of it.
  void obstacle_added(const Object* o) {
    if (map) map->add({o->getAABB().min_, o->getAABB().max_});
  }

  // Any change of the cell: the bounds against it go (a self pair's stays).
  void drop_bounds() {
    for (Bound& b : bounds) b.valid = false;
    for (std::size_t k = 0; k < cert.valid.size(); ++k) {
      if (k < self_item(0) || k >= load_vs(0)) drop_item(k);
    }
  }

  // Whether self pair k is provably farther apart than `need` at relative pose X_ab.
  bool pair_clear_by_bound(std::size_t k, const Pose& X_ab, double need) const {
    const PairBound& b = self_bounds[k];
    return bounds_on && b.valid &&
           b.distance - kGjkTolerance - displacement(b.X_ab, X_ab, radius[self[k].b]) > need + kBoundSlack;
  }
  // FCL's distance between convex shapes (GJK) is within this of the true one [m].
  static constexpr double kGjkTolerance = 1e-4;

  // Whether the solid in `slot`, at pose X_W with world box `box` and within `reach` of its
  // origin, is provably farther than `need` from every obstacle: by the bound it holds, or else
  // by a fresh one from the obstacle boxes near it. False means: take the exact test.
  bool clear_by_bound(std::size_t slot, const Pose& X_W, const WorldBox& box, double reach, double need, bool floor,
                      std::size_t& skips, double& lower);
};

bool CollisionWorld::Impl::clear_by_bound(std::size_t slot, const Pose& X_W, const WorldBox& box, double reach,
                                          double need, bool floor, std::size_t& skips, double& lower) {
  lower = -std::numeric_limits<double>::infinity();
  if (!bounds_on) return false;
  Bound& b = bounds[slot];
  if (b.valid && b.clear - displacement(b.X, X_W, reach) > need + kBoundSlack) {
    lower = b.clear - displacement(b.X, X_W, reach);
    ++skips;
    return true;
  }
  // The map first: in the open it gives decimetres for a few lookups, where the probe gives
  // at most kBoundProbe for a walk of the obstacle tree.
  double mapped = clearance_map().lower_bound({box.lo, box.hi}, kBoundProbe);
  if (floor) mapped = std::min(mapped, std::max(0.0, box.lo.z() - floor_top));
  if (mapped > kBoundProbe && mapped > need + kBoundSlack) {
    b = {true, X_W, mapped};
    lower = mapped;
    ++map_answers;
    ++skips;
    return true;
  }
  const Vec3 centre = (box.lo + box.hi) / 2.0;
  const Vec3 side = box.hi - box.lo + Vec3::Constant(2.0 * kBoundProbe);
  probe_box->side = side;
  probe_box->computeLocalAABB();
  probe.setTransform(make_pose(centre));
  probe.computeAABB();
  NearQuery near;
  near.probe = &probe;
  near.box = box;
  near.floor = floor;
  near.enough = need + kBoundSlack;
  manager.collide(&probe, &near, on_near);
  if (near.nearest <= near.enough) return false;
  b = {true, X_W, std::max(mapped, std::min(kBoundProbe, near.nearest))};
  lower = b.clear;
  ++skips;
  return true;
}

namespace {
struct GatherQuery {
  const Object* probe = nullptr;
  std::vector<internal::AlignedBox>* out = nullptr;
};

bool on_gather(Object* o1, Object* o2, void* data) {
  auto* g = static_cast<GatherQuery*>(data);
  const Object* other = o1 == g->probe ? o2 : o1;
  if (static_cast<const Tag*>(other->getUserData())->kind == Kind::kFloor) return false;
  g->out->push_back({other->getAABB().min_, other->getAABB().max_});
  return false;
}
}  // namespace

void CollisionWorld::Impl::gather(const internal::AlignedBox& region, std::vector<internal::AlignedBox>& out) {
  probe_box->side = region.hi - region.lo;
  probe_box->computeLocalAABB();
  probe.setTransform(make_pose((region.lo + region.hi) / 2.0));
  probe.computeAABB();
  GatherQuery g{&probe, &out};
  manager.collide(&probe, &g, on_gather);
}

// The reach of a body fixed in frame 6 (a solid there, or the carried object), from the
// origin of each joint's frame: its centre's distance from frame 6 plus its radius, plus the
// chain's offsets back to that frame.
namespace {
std::array<double, robot::kAxes> reach_of(const robot::RobotGeometry& g, int body, const Vec3& centre, double radius) {
  std::array<double, robot::kAxes> r{};
  double R = centre.norm() + radius;
  for (int k = body; k >= 1; --k) {
    r[static_cast<std::size_t>(k - 1)] = R;
    R += g.joints()[static_cast<std::size_t>(k - 1)].origin.norm();
  }
  return r;
}
}  // namespace

void CollisionWorld::Impl::load_reach(const robot::RobotGeometry& g, const Pose& X_FO, double reach) {
  const Reach r = reach_of(g, robot::kAxes, g.X_6F() * X_FO.translation(), reach);
  item_reach[load_env()] = r;
  const auto& solids = g.solids();
  for (std::size_t i = 0; i < n_solids; ++i) {
    Reach rel = r;  // relative to solid i only the joints after its body count
    for (int k = 1; k <= robot::body_of(solids[i].frame); ++k) rel[static_cast<std::size_t>(k - 1)] = 0.0;
    item_reach[load_vs(i)] = rel;
  }
  refresh_reach_max();
}

static_assert(robot::kAxes == 6, "certify() sums six joints' motions");

bool CollisionWorld::Impl::certify(const robot::Joints& q, bool padded, bool load) {
  const auto& budget = padded ? cert.budget_padded : cert.budget;
  const auto& wake = padded ? cert.wake_padded : cert.wake;
  const std::size_t n = load ? cert.lower.size() : self_item(self.size());
  const robot::Joints& l = cert.last;
  cert.travel += std::abs(q[0] - l[0]) + std::abs(q[1] - l[1]) + std::abs(q[2] - l[2]) + std::abs(q[3] - l[3]) +
                 std::abs(q[4] - l[4]) + std::abs(q[5] - l[5]);
  cert.last = q;
  // The travel counts from a recent origin, so that its rounding stays far below kBoundSlack.
  if (cert.travel > kTravelRebase) {
    for (std::size_t k = 0; k < cert.wake.size(); ++k) {
      cert.wake[k] -= cert.travel;
      cert.wake_padded[k] -= cert.travel;
    }
    cert.travel = 0.0;
  }
  const double travel = cert.travel;
  // First, branch-free, which items the running bound keeps; then the others summed joint by
  // joint (a few per configuration: the loop's branches would mostly be mispredicted).
  const double* w = wake.data();
  char* holds = cert.holds.data();
  std::size_t* lapsed = cert.lapsed.data();
  std::size_t m = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const bool keeps = travel < w[k];
    holds[k] = keeps;
    lapsed[m] = k;
    m += !keeps;
  }
  for (std::size_t i = 0; i < m; ++i) {
    const std::size_t k = lapsed[i];
    if (!(budget[k] > 0.0)) continue;
    const Reach& r = cert.reach[k];
    const robot::Joints& c = cert.q[k];
    const double moved = r[0] * std::abs(q[0] - c[0]) + r[1] * std::abs(q[1] - c[1]) + r[2] * std::abs(q[2] - c[2]) +
                         r[3] * std::abs(q[3] - c[3]) + r[4] * std::abs(q[4] - c[4]) + r[5] * std::abs(q[5] - c[5]);
    if (moved < budget[k]) {
      holds[k] = 1;
      set_wake(k, moved);
    }
  }
  // Without a load its items are not asked (the carried object's against the cell sits
  // between the solids' and the pairs'; those against the arm come last, beyond n).
  bool all = bounds_on;
  for (std::size_t i = 0; i < m; ++i) all = all && (holds[lapsed[i]] || (!load && lapsed[i] == load_env()));
  return all;
}

CollisionWorld::CollisionWorld(const scene::Scene& scene, const robot::RobotGeometry& geometry, double shrink,
                               double margin)
    : impl_(std::make_unique<Impl>()), scene_(&scene), geometry_(&geometry), X_WB_(scene.robot().X_WB) {
  const auto& objects = scene.objects();
  const auto& zones = scene.zones();
  impl_->shrink = shrink;
  impl_->margin = margin;
  impl_->tags.resize(objects.size() + zones.size() + 1);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    impl_->tags[i] = {Kind::kObject, static_cast<int>(i)};
    // An object that names a mesh is its triangles (inside its box); any other, its box.
    auto o = objects[i].mesh ? make_shape(internal::mesh_geometry(*objects[i].mesh, shrink), objects[i].X_WO)
                             : make_box(shrunk(objects[i].size, shrink), objects[i].X_WO);
    o->setUserData(&impl_->tags[i]);
    impl_->env.push_back(std::move(o));
  }
  // Keep-out zones at their full size: touching one is entering it.
  for (std::size_t k = 0; k < zones.size(); ++k) {
    if (!zones[k].keep_out()) continue;
    Tag& tag = impl_->tags[objects.size() + k];
    tag = {Kind::kZone, static_cast<int>(k)};
    auto o = make_box(zones[k].size, zones[k].X_WZ);
    o->setUserData(&tag);
    impl_->zones.push_back(std::move(o));
  }
  impl_->tags.back() = {Kind::kFloor, -1};
  // The floor: a slab whose top is the plane z = 0 (less the shrink, like every other box).
  impl_->floor = make_box(Vec3(100, 100, 1), make_pose(Vec3(0, 0, -0.5 - shrink)));
  impl_->floor->setUserData(&impl_->tags.back());
  std::vector<Object*> all;
  for (auto& o : impl_->env) all.push_back(o.get());
  for (auto& o : impl_->zones) all.push_back(o.get());
  all.push_back(impl_->floor.get());
  impl_->manager.registerObjects(all);
  impl_->manager.setup();
  impl_->floor_top = impl_->floor->getAABB().max_.z();
  {
    // The map covers all the arm, its tool and a load can reach, with a metre to spare.
    double reach = geometry.X_6F().translation().norm() + geometry.X_FT().translation().norm() + 1.0;
    for (const auto& j : geometry.joints()) reach += j.origin.norm();
    const Vec3 base = X_WB_.translation();
    impl_->map_extent = {base - Vec3::Constant(reach), base + Vec3::Constant(reach)};
  }
  for (const robot::Solid& s : geometry.solids()) {
    for (double pad : {0.0, margin}) {
      std::shared_ptr<fcl::CollisionGeometryd> g;
      if (s.shape == robot::Solid::Shape::kBox) {
        g = std::make_shared<fcl::Boxd>(s.size.x() + 2 * pad, s.size.y() + 2 * pad, s.size.z() + 2 * pad);
      } else {
        g = std::make_shared<fcl::Capsuled>(s.radius() + pad, s.length());
      }
      (pad == 0.0 ? impl_->robot : impl_->robot_padded).push_back(std::make_unique<Object>(g));
    }
    impl_->radius.push_back(bounding_radius(s, 0.0));
    impl_->radius_padded.push_back(bounding_radius(s, margin));
    // A box grown by the margin on every face reaches √3 margins beyond a corner.
    impl_->pad_reach.push_back(s.shape == robot::Solid::Shape::kBox ? std::sqrt(3.0) * margin : margin);
  }
  impl_->carried_pad_reach = std::sqrt(3.0) * margin;
  impl_->bounds.resize(geometry.solids().size() + 1);
  for (const robot::Solid& s : geometry.solids()) impl_->X_LS.push_back(s.X_LS);
  impl_->jaw_opening = geometry.gripper().max_opening;
  for (const robot::SolidPair& p : robot::solid_pairs(geometry, margin)) {
    if (p.relation != robot::PairRelation::kChecked) continue;
    impl_->self.push_back(p);
    impl_->self_pad.push_back(std::min(margin, relative_travel_half(geometry, p, kSampleAngle)));
  }
  impl_->self_bounds.resize(impl_->self.size());
  // The certificate's items: their reach per joint and the clearance each needs.
  Impl& m = *impl_;
  const auto& solids = geometry.solids();
  m.n_solids = solids.size();
  const std::size_t items = m.n_solids + 1 + m.self.size() + m.n_solids;
  m.item_reach.assign(items, Impl::Reach{});
  m.item_need.assign(items, 0.0);
  m.item_need_padded.assign(items, 0.0);
  m.cert.lower.assign(items, 0.0);
  m.cert.valid.assign(items, 0);
  m.cert.q.assign(items, robot::Joints{});
  m.cert.holds.assign(items, 0);
  m.cert.lapsed.assign(items, 0);
  m.cert.wake.assign(items, -std::numeric_limits<double>::infinity());
  m.cert.wake_padded.assign(items, -std::numeric_limits<double>::infinity());
  m.cert.budget.assign(items, -std::numeric_limits<double>::infinity());
  m.cert.budget_padded.assign(items, -std::numeric_limits<double>::infinity());
  m.posed.assign(m.n_solids, 0);
  for (std::size_t j = 0; j < m.joint_axes.size(); ++j) m.joint_axes[j] = geometry.joints()[j].axis.normalized();
  std::vector<Impl::Reach> solid_reach;
  for (std::size_t i = 0; i < m.n_solids; ++i) {
    const robot::Solid& s = solids[i];
    const auto in_frame = [&](const Vec3& c) { return s.frame == robot::kFlangeFrame ? Vec3(geometry.X_6F() * c) : c; };
    Impl::Reach r = reach_of(geometry, robot::body_of(s.frame), in_frame(s.X_LS.translation()), m.radius[i]);
    if (s.jaw) {  // at every opening (see relative_travel_half)
      const Impl::Reach closed = reach_of(geometry, robot::body_of(s.frame), in_frame(jaw_closed_centre(s)), m.radius[i]);
      for (std::size_t k = 0; k < r.size(); ++k) r[k] = std::max(r[k], closed[k]);
    }
    solid_reach.push_back(r);
    m.item_reach[i] = solid_reach.back();
    m.item_need_padded[i] = m.pad_reach[i];
  }
  m.item_need_padded[m.load_env()] = m.carried_pad_reach;
  for (std::size_t k = 0; k < m.self.size(); ++k) {
    // The solid further along the chain moves relative to the other by the joints in between.
    std::size_t a = m.self[k].a, b = m.self[k].b;
    if (robot::body_of(solids[a].frame) > robot::body_of(solids[b].frame)) std::swap(a, b);
    Impl::Reach r = solid_reach[b];
    for (int j = 1; j <= robot::body_of(solids[a].frame); ++j) r[static_cast<std::size_t>(j - 1)] = 0.0;
    m.item_reach[m.self_item(k)] = r;
    m.item_need_padded[m.self_item(k)] = m.self_pad[k];
  }
  for (std::size_t i = 0; i < m.n_solids; ++i) m.item_need_padded[m.load_vs(i)] = m.carried_pad_reach;
  m.refresh_reach_max();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

std::size_t CollisionWorld::self_pairs() const { return impl_->self.size(); }
std::size_t CollisionWorld::map_bounds() const { return impl_->map_answers; }

void CollisionWorld::use_clearance_bounds(bool on) {
  impl_->bounds_on = on;
  impl_->drop_bounds();
  for (std::size_t k = 0; k < impl_->cert.valid.size(); ++k) impl_->drop_item(k);
  for (auto& b : impl_->self_bounds) b.valid = false;
}

void CollisionWorld::set_jaw_opening(double opening) {
  const robot::GripperDescription& gd = geometry_->gripper();
  // Never wider than the jaws stand in the geometry: every reach the certificates use holds.
  opening = std::clamp(opening, 0.0, gd.max_opening);
  if (opening == impl_->jaw_opening) return;
  impl_->jaw_opening = opening;
  Impl& m = *impl_;
  const auto& solids = geometry_->solids();
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (!solids[i].jaw) continue;
    const double side = solids[i].X_LS.translation().x() < 0.0 ? -1.0 : 1.0;
    m.X_LS[i].translation().x() = side * gd.jaw_centre(opening);
    // What was known of the jaw at its old place no longer holds.
    m.bounds[i].valid = false;
    m.drop_item(i);
    for (std::size_t k = 0; k < m.self.size(); ++k) {
      if (m.self[k].a != i && m.self[k].b != i) continue;
      m.self_bounds[k].valid = false;
      m.drop_item(m.self_item(k));
    }
    m.drop_item(m.load_vs(i));
  }
}

double CollisionWorld::jaw_opening() const { return impl_->jaw_opening; }

void CollisionWorld::move_object(int index, const Pose& X_WO) {
  Object* o = impl_->env[static_cast<std::size_t>(index)].get();
  o->setTransform(X_WO);
  o->computeAABB();
  if (index != carried_) {
    impl_->manager.update(o);
    impl_->obstacle_added(o);  // where it stood, the map keeps it: a bound only less tight
  }
  impl_->drop_bounds();
}

void CollisionWorld::attach(int index, const Pose& X_TO) {
  if (carried_ >= 0) detach(impl_->env[static_cast<std::size_t>(carried_)]->getTransform());
  carried_ = index;
  impl_->drop_bounds();
  impl_->manager.unregisterObject(impl_->env[static_cast<std::size_t>(index)].get());
  const Vec3 size = shrunk(scene_->objects()[static_cast<std::size_t>(index)].size, impl_->shrink);
  impl_->carried = make_box(size, Pose::Identity());
  impl_->carried->setUserData(&impl_->tags[static_cast<std::size_t>(index)]);
  impl_->carried_padded = make_box(size + Vec3::Constant(2 * impl_->margin), Pose::Identity());
  impl_->carried_padded->setUserData(&impl_->tags[static_cast<std::size_t>(index)]);
  impl_->carried_radius = size.norm() / 2.0;
  impl_->carried_radius_padded = impl_->carried_radius + std::sqrt(3.0) * impl_->margin;
  impl_->X_TO = X_TO;
  impl_->load_reach(*geometry_, geometry_->X_FT() * X_TO, impl_->carried_radius);
  // The carried object moves with the flange: against the tool's solids it is a fixed relation,
  // decided here once (the jaws hold it; anything else of the tool it overlaps, it always will).
  // The arm's other solids move relative to it and are checked at every configuration.
  impl_->carried_vs.clear();
  impl_->carried_stuck.reset();
  const auto& solids = geometry_->solids();
  const Pose X_FO = geometry_->X_FT() * X_TO;
  for (std::size_t i = 0; i < solids.size(); ++i) {
    const robot::Solid& s = solids[i];
    if (robot::body_of(s.frame) != robot::kAxes) {
      impl_->carried_vs.push_back(i);
      continue;
    }
    if (s.jaw || impl_->carried_stuck) continue;
    const Pose X_FS = s.frame == robot::kFlangeFrame ? s.X_LS : geometry_->X_6F().inverse() * s.X_LS;
    impl_->robot[i]->setTransform(X_FS);
    impl_->robot[i]->computeAABB();
    impl_->carried->setTransform(X_FO);
    impl_->carried->computeAABB();
    if (collide(impl_->robot[i].get(), impl_->carried.get())) impl_->carried_stuck = i;
  }
}

void CollisionWorld::detach(const Pose& X_WO) {
  if (carried_ < 0) return;
  Object* o = impl_->env[static_cast<std::size_t>(carried_)].get();
  o->setTransform(X_WO);
  o->computeAABB();
  impl_->manager.registerObject(o);
  impl_->obstacle_added(o);
  impl_->drop_bounds();
  impl_->carried.reset();
  impl_->carried_padded.reset();
  impl_->carried_vs.clear();
  impl_->carried_stuck.reset();
  carried_ = -1;
}

std::optional<Contact> CollisionWorld::check(const robot::Joints& q, const Allowed& allowed, bool padded) const {
  ++checks_;
  Impl& m = *impl_;
  const bool loaded = carried_ >= 0;
  // A load stuck in the tool is a hit at every configuration: no certificate answers for it.
  if (m.certify(q, padded, loaded) && !(loaded && m.carried_stuck)) {
    ++certified_;
    return std::nullopt;
  }
  const auto& holds = m.cert.holds;
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  const auto X_BL = geometry_->frames(q);
  const auto& solids = geometry_->solids();
  // An item's reach from each axis here (joint_axes.hpp), which its certificate charges where
  // it is less than the item's reach over all configurations.
  internal::JointAxes axes;
  bool axes_known = false;
  auto local_reach = [&](const Vec3& centre_B, double radius) {
    if (!axes_known) {
      axes.set(X_BL, m.joint_axes);
      axes_known = true;
    }
    return axes.reach(centre_B, radius);
  };
  auto solid_centre = [&](std::size_t i) -> Vec3 {  // a jaw's where its opening puts it
    return X_BL[static_cast<std::size_t>(solids[i].frame)] * m.X_LS[i].translation();
  };
  const auto& robot = padded ? m.robot_padded : m.robot;
  // The solids' collision objects are posed when an item first needs them, each frame's world
  // pose once for all its solids (the product X_WB·X_BL·X_LS is evaluated left to right, so
  // the poses are the same to the bit).
  std::fill(m.posed.begin(), m.posed.end(), 0);
  std::array<Pose, robot::kFrames> X_WL;
  std::array<bool, robot::kFrames> world_posed{};
  auto frame_in_world = [&](std::size_t f) -> const Pose& {
    if (!world_posed[f]) {
      X_WL[f] = X_WB_ * X_BL[f];
      world_posed[f] = true;
    }
    return X_WL[f];
  };
  auto pose = [&](std::size_t i) -> Object* {
    Object* o = robot[i].get();
    if (!m.posed[i]) {
      const robot::Solid& s = solids[i];
      o->setTransform(frame_in_world(static_cast<std::size_t>(s.frame)) * m.X_LS[i]);
      o->computeAABB();
      m.posed[i] = 1;
    }
    return o;
  };
  auto hit_env = [&](const std::string& part, const std::string& what, bool carried, const Tag& tag) {
    Contact c;
    c.part = part;
    c.what = what;
    c.carried = carried;
    c.kind = tag.kind;
    c.obstacle_index = tag.index;
    switch (tag.kind) {
      case Kind::kFloor: c.obstacle = "the floor"; break;
      case Kind::kZone:
        c.obstacle = "the keep-out zone " + scene_->zones()[static_cast<std::size_t>(tag.index)].name;
        break;
      default: c.obstacle = scene_->objects()[static_cast<std::size_t>(tag.index)].name; break;
    }
    return c;
  };
  auto hit_robot = [&](const std::string& part, const std::string& what, bool carried, std::size_t solid) {
    Contact c;
    c.part = part;
    c.what = what;
    c.carried = carried;
    c.kind = Kind::kRobot;
    c.obstacle_index = static_cast<int>(solid);
    c.obstacle = as_obstacle(solids[solid]);
    return c;
  };
  // The robot against the cell.
  for (std::size_t i = 0; i < solids.size(); ++i) {
    if (holds[i]) continue;
    const robot::Solid& s = solids[i];
    Object* o = pose(i);
    const Pose& X_WS = o->getTransform();
    const bool floor = s.frame >= 2;  // the base and the column stand on the floor
    double lower = kNone;
    const bool clear = m.clear_by_bound(i, X_WS, world_box(s, X_WS), m.radius[i], padded ? m.pad_reach[i] : 0.0,
                                        floor, bound_skips_, lower);
    const Impl::Reach here = local_reach(solid_centre(i), m.radius[i]);
    m.set_item(i, q, lower, &here);
    if (clear) continue;
    ++exact_queries_;
    Query query;
    query.self = o;
    query.allowed = s.gripper ? &allowed.gripper : nullptr;
    query.floor = floor;
    m.manager.collide(o, &query, on_pair);
    if (query.hit) return hit_env(s.part, s.part, false, *query.hit);
  }
  // The carried object against the cell.
  const scene::Object* load = loaded ? &scene_->objects()[static_cast<std::size_t>(carried_)] : nullptr;
  const std::string load_words = load ? "the " + (load->type.empty() ? std::string("object") : load->type) + " in the gripper" : "";
  Object* held = nullptr;
  Vec3 load_centre = Vec3::Zero();  // in the base frame
  if (load) {
    const Pose X_WT = frame_in_world(robot::kFlangeFrame) * geometry_->X_FT();
    held = (padded ? m.carried_padded : m.carried).get();
    const Pose X_WO = X_WT * m.X_TO;
    load_centre = X_BL[robot::kFlangeFrame] * (geometry_->X_FT() * m.X_TO.translation());
    held->setTransform(X_WO);
    held->computeAABB();
    if (!holds[m.load_env()]) {
      const Vec3 size = shrunk(load->size, m.shrink);
      double lower = kNone;
      const bool clear = m.clear_by_bound(solids.size(), X_WO, world_box(size, X_WO), m.carried_radius,
                                          padded ? m.carried_pad_reach : 0.0, true, bound_skips_, lower);
      const Impl::Reach here = local_reach(load_centre, m.carried_radius);
      m.set_item(m.load_env(), q, lower, &here);
      if (!clear) {
        ++exact_queries_;
        Query query;
        query.self = held;
        query.allowed = &allowed.carried;
        m.manager.collide(held, &query, on_pair);
        if (query.hit) return hit_env(load->name, load_words, true, *query.hit);
      }
    }
  }
  // The arm against itself. Two links move relative to each other only through the joints
  // between them, often by far less than the margin between two samples: a padded check keeps
  // each pair apart by half what it can travel between samples (at most the margin).
  for (std::size_t k = 0; k < m.self.size(); ++k) {
    if (holds[m.self_item(k)]) continue;
    const robot::SolidPair& p = m.self[k];
    const double pad = padded ? m.self_pad[k] : 0.0;
    const double reach = m.radius[p.a] + m.radius[p.b] + pad;
    const Object* a = pose(p.a);
    const Object* b = pose(p.b);
    const double apart = (b->getTranslation() - a->getTranslation()).norm();
    double lower = apart - m.radius[p.a] - m.radius[p.b];
    // The pair moves apart only by the joints between them: those of the solid further along.
    const std::size_t outer = solids[p.b].frame >= solids[p.a].frame ? p.b : p.a;
    const Impl::Reach here = local_reach(solid_centre(outer), m.radius[outer]);
    if (apart > reach) {
      m.set_item(m.self_item(k), q, lower, &here);
      continue;
    }
    // Their boxes aligned with the world (already computed, grown by the margin in a padded
    // check, which is at least the pair's clearance) must meet too.
    if (!a->getAABB().overlap(b->getAABB())) {
      const WorldBox box{a->getAABB().min_, a->getAABB().max_};
      m.set_item(m.self_item(k), q, std::max(lower, box_distance(box, b->getAABB().min_, b->getAABB().max_)), &here);
      continue;
    }
    const Pose X_ab = a->getTransform().inverse(Eigen::Isometry) * b->getTransform();
    if (m.pair_clear_by_bound(k, X_ab, pad)) {
      const auto& pb = m.self_bounds[k];
      m.set_item(m.self_item(k), q, pb.distance - Impl::kGjkTolerance - displacement(pb.X_ab, X_ab, m.radius[p.b]),
                 &here);
      ++bound_skips_;
      continue;
    }
    m.set_item(m.self_item(k), q, kNone);
    if (padded) {  // the poses are on the padded solids; the exact ones are needed here
      for (std::size_t i : {p.a, p.b}) {
        m.robot[i]->setTransform(robot[i]->getTransform());
        m.robot[i]->computeAABB();
      }
      ++exact_queries_;
      const double d = distance(m.robot[p.a].get(), m.robot[p.b].get());
      m.self_bounds[k] = {true, X_ab, d};
      m.set_item(m.self_item(k), q, d - Impl::kGjkTolerance, &here);
      if (d > pad) continue;
    } else if (++exact_queries_; !collide(a, b)) {
      continue;
    }
    // The solid further along the chain is the one that moved onto the other.
    const bool b_moves = solids[p.b].frame >= solids[p.a].frame;
    const std::string& mover = solids[b_moves ? p.b : p.a].part;
    return hit_robot(mover, mover, false, b_moves ? p.a : p.b);
  }
  // The carried object against the arm and the tool.
  if (load) {
    if (m.carried_stuck) return hit_robot(load->name, load_words, true, *m.carried_stuck);
    const double r_held = padded ? m.carried_radius_padded : m.carried_radius;
    // The load moves relative to solid i by the joints after i's body: from the load's reach.
    const Impl::Reach load_here = local_reach(load_centre, m.carried_radius);
    // The tool's solids move with the load: attach() decided them once (carried_stuck).
    for (std::size_t i = 0; i < solids.size(); ++i) {
      if (!m.cert.valid[m.load_vs(i)]) m.set_item(m.load_vs(i), q, std::numeric_limits<double>::infinity());
    }
    for (std::size_t i : m.carried_vs) {
      const std::size_t item = m.load_vs(i);
      if (holds[item]) continue;
      const Object* o = pose(i);
      const double reach = r_held + m.radius[i];
      const double apart = (o->getTranslation() - held->getTranslation()).norm();
      const double lower = apart - m.carried_radius - m.radius[i];
      if (apart > reach) {
        m.set_item(item, q, lower, &load_here);
        continue;
      }
      if (!o->getAABB().overlap(held->getAABB())) {
        const WorldBox box{held->getAABB().min_, held->getAABB().max_};
        m.set_item(item, q, std::max(lower, box_distance(box, o->getAABB().min_, o->getAABB().max_)), &load_here);
        continue;
      }
      m.set_item(item, q, kNone);
      if (padded) {
        m.robot[i]->setTransform(o->getTransform());
        m.robot[i]->computeAABB();
      }
      if (collide(m.robot[i].get(), held)) return hit_robot(load->name, load_words, true, i);
    }
  }
  return std::nullopt;
}

}  // namespace mortar::execute
