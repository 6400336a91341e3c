// Bonded walls from the supply: the whole bricks, and the half bricks, queen closers and
// lintel the bond needs, told apart by their size (within a tolerance), never by their names.
#include <algorithm>
#include <cmath>
#include <map>

#include "bond.hpp"
#include "supply.hpp"
#include "surface.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Along;
using primitives::Bond;

constexpr double kSizeTol = 0.003;   // [m] a whole brick's size, a piece's width and height
constexpr double kCutTol = 0.012;    // [m] a half brick's length, a closer's width (cut by hand)
constexpr double kLintelDeep = 0.02; // [m] a lintel may be this much deeper than the wall

std::string mm(double m) { return std::to_string(static_cast<int>(std::lround(m * 1000))) + " mm"; }

bool near(double a, double b, double tol) { return std::abs(a - b) <= tol; }

// An object sorted into a piece kind, and whether it must turn a quarter so that the side the
// bond lays along the wall does.
struct Sorted {
  const scene::Object* object;
  bool turn;
};

struct Supply {
  Vec3 whole = Vec3::Zero();  // the whole brick's size (x the long side)
  std::map<PieceKind, std::vector<Sorted>> by_kind;
  std::vector<const scene::Object*> lintel_like;  // long objects of the right section, any length
};

// The most common size among the objects of `type` (to the millimetre), x its long side.
Vec3 modal_size(const std::vector<const scene::Object*>& objs) {
  std::map<std::tuple<long, long, long>, int> n;
  std::tuple<long, long, long> best{0, 0, 0};
  for (const auto* o : objs) {
    const double a = std::max(o->size.x(), o->size.y()), b = std::min(o->size.x(), o->size.y());
    const auto key = std::make_tuple(std::lround(a * 1000), std::lround(b * 1000), std::lround(o->size.z() * 1000));
    if (++n[key] > n[best]) best = key;
  }
  return Vec3(std::get<0>(best), std::get<1>(best), std::get<2>(best)) / 1000.0;
}

Supply sort_supply(const std::vector<const scene::Object*>& pool, const std::string& type, double joint) {
  Supply s;
  std::vector<const scene::Object*> of_type;
  for (const auto* o : pool) {
    if (same_type(o->type, type)) of_type.push_back(o);
  }
  s.whole = modal_size(of_type);
  const double L = s.whole.x(), W = s.whole.y(), H = s.whole.z();
  for (const auto* o : pool) {
    const double x = o->size.x(), y = o->size.y(), z = o->size.z();
    const double lo = std::min(x, y), hi = std::max(x, y);
    const bool course_high = near(z, H, kSizeTol);
    if (course_high && same_type(o->type, type) && near(hi, L, kSizeTol) && near(lo, W, kSizeTol)) {
      s.by_kind[PieceKind::kWhole].push_back({o, y > x});
    } else if (course_high && near(lo, W, kSizeTol) && near(hi, (L - joint) / 2, kCutTol) && hi < L - kCutTol) {
      // A half: its cut length along the wall, its width across.
      const bool x_is_width = near(x, W, kSizeTol) && !near(y, W, kSizeTol);
      s.by_kind[PieceKind::kHalf].push_back({o, x_is_width});
    } else if (course_high && near(hi, L, kSizeTol) && near(lo, (W - joint) / 2, kCutTol) && lo < W - kCutTol) {
      s.by_kind[PieceKind::kCloser].push_back({o, y > x});  // laid across: its length spans the wall
    } else {
      const double courses = z / H;
      if (hi > L + kCutTol && lo >= W - kSizeTol && lo <= W + kLintelDeep && courses >= 1 - 1e-9 &&
          near(courses, std::round(courses), kSizeTol / H)) {
        s.lintel_like.push_back(o);
      }
    }
  }
  // Pick order: the highest top first, so nothing is pulled from under another object; and
  // of one kind only those lying the same way (the pattern turns them all alike).
  for (auto& [kind, v] : s.by_kind) {
    std::stable_sort(v.begin(), v.end(), [](const Sorted& a, const Sorted& b) {
      return a.object->box().top_z() > b.object->box().top_z() + 1e-6;
    });
    const auto turned = std::count_if(v.begin(), v.end(), [](const Sorted& q) { return q.turn; });
    const bool most_turn = 2 * turned > static_cast<long>(v.size());
    std::erase_if(v, [&](const Sorted& q) { return q.turn != most_turn; });
  }
  return s;
}

// Half-brick, closer and lintel sizes as the supply has them (the largest of each kind).
BondSizes sizes_of(const Supply& s) {
  BondSizes b;
  b.length = s.whole.x();
  b.width = s.whole.y();
  b.height = s.whole.z();
  auto largest = [&](PieceKind k, auto dim) -> std::optional<double> {
    auto it = s.by_kind.find(k);
    if (it == s.by_kind.end() || it->second.empty()) return std::nullopt;
    double m = 0;
    for (const auto& q : it->second) m = std::max(m, dim(*q.object));
    return m;
  };
  b.half = largest(PieceKind::kHalf, [&](const scene::Object& o) {
    return near(o.size.x(), b.width, kSizeTol) && !near(o.size.y(), b.width, kSizeTol) ? o.size.y() : o.size.x();
  });
  b.closer = largest(PieceKind::kCloser, [](const scene::Object& o) { return std::min(o.size.x(), o.size.y()); });
  return b;
}

std::string refuse_missing(const primitives::Wall& w, PieceKind k, int need, int have, const BondSizes& s,
                           const std::string& type) {
  std::string what = to_string(k) + "s";
  std::string like;
  if (k == PieceKind::kHalf) {
    like = " (a half brick is about " + mm((s.length - w.joint_gap) / 2) + " long, " + mm(s.width) + " wide and " +
           mm(s.height) + " high)";
  } else if (k == PieceKind::kCloser) {
    like = " (a queen closer is a " + type + " cut along its length, about " + mm(s.length) + " by " +
           mm((s.width - w.joint_gap) / 2) + " by " + mm(s.height) + ")";
  } else if (k == PieceKind::kWhole) {
    what = plural(type, 2);
  }
  const std::string bond = w.bond == Bond::kRunning ? "running bond" : w.bond == Bond::kEnglish ? "English bond" : "Flemish bond";
  std::string msg = "The wall in " + bond + " needs " + std::to_string(need) + " " + what + like + ", and " +
                    (have == 0 ? "the supply has none" : "the supply has only " + std::to_string(have)) + ".";
  if (k != PieceKind::kWhole && !w.corner && !w.opening) msg += " I can lay it in stack bond instead: say \"stack bond\".";
  else if (k != PieceKind::kWhole) msg += " Put some in the supply, or ask for a plain wall in stack bond.";
  else msg += " Ask for a smaller wall, or name another source.";
  return msg;
}

// The lintel for the opening: the shortest object of the wall's section that spans the gap
// with a bearing on each side.
Expected<const scene::Object*> lintel_for(const Supply& s, const primitives::Opening& o, double W) {
  const double need = o.width + 2 * kMinBearing;
  const scene::Object* best = nullptr;
  const scene::Object* longest = nullptr;
  for (const auto* c : s.lintel_like) {
    const double len = std::max(c->size.x(), c->size.y());
    if (!longest || len > std::max(longest->size.x(), longest->size.y())) longest = c;
    if (len + 1e-9 >= need && (!best || len < std::max(best->size.x(), best->size.y()))) best = c;
  }
  if (best) return best;
  std::string msg = "A " + metres(o.width) + " opening needs a lintel over it: an object at least " + metres(need) +
                    " long (the gap and " + mm(kMinBearing) + " of bearing on each side), about " + mm(W) +
                    " deep and a whole number of courses high. ";
  msg += longest ? "The longest in the supply, " + longest->name + ", is only " +
                       metres(std::max(longest->size.x(), longest->size.y())) + " long."
                 : "The supply has none.";
  return Error(ErrorCode::kInfeasible, msg + " Put a lintel in the supply, or ask for the wall without the opening.");
}

// Local (x, y) of a point of the wall's frame (u along, v across from its front face),
// about the footprint's centre.
Eigen::Vector2d local(Along along, double u, double v) {
  return along == Along::kLeftRight ? Eigen::Vector2d(u, v) : Eigen::Vector2d(-v, u);
}

Pattern pattern_of(const BondedWall& bw, const BondSizes& s, Along along, const std::map<PieceKind, bool>& turn) {
  Pattern p;
  const Eigen::Vector2d ext = local(along, bw.ext_u, bw.ext_v).cwiseAbs();
  p.ext_x = ext.x();
  p.ext_y = ext.y();
  const double base = along == Along::kLeftRight ? 0.0 : kPi / 2;
  std::vector<Piece> pieces = bw.pieces;
  std::stable_sort(pieces.begin(), pieces.end(), [](const Piece& a, const Piece& b) { return a.course < b.course; });
  for (const auto& pc : pieces) {
    const Eigen::Vector2d q = local(along, pc.u - bw.ext_u / 2, pc.v - bw.ext_v / 2);
    auto it = turn.find(pc.kind);
    const bool t = it != turn.end() && it->second;
    const double yaw = base + (pc.across ? kPi / 2 : 0.0) + (t ? kPi / 2 : 0.0);
    p.slots.push_back({q.x(), q.y(), yaw, pc.course * s.height, static_cast<int>(pc.kind)});
  }
  return p;
}

std::string summary_of(const primitives::Wall& w, const BondedWall& bw, const std::string& type,
                       const std::string& target, const std::string& lintel) {
  const int whole = count_of(bw, PieceKind::kWhole), halves = count_of(bw, PieceKind::kHalf);
  const int closers = count_of(bw, PieceKind::kCloser);
  const std::string bond = w.bond == Bond::kRunning ? "running-bond" : w.bond == Bond::kEnglish ? "English-bond"
                         : w.bond == Bond::kFlemish ? "Flemish-bond" : "stack-bond";
  std::string s = "a " + std::to_string(w.layers) + "-layer " + bond + (w.corner ? " L-shaped" : "") + " wall of " +
                  std::to_string(whole) + " " + plural(type, whole);
  if (halves) s += ", " + std::to_string(halves) + (halves == 1 ? " half " + type : " half " + plural(type, 2));
  if (closers) s += ", " + std::to_string(closers) + (closers == 1 ? " queen closer" : " queen closers");
  if (!lintel.empty()) s += " and the lintel " + lintel;
  s += " on " + target;
  if (w.corner) {
    s += " (" + std::to_string(w.per_layer) + " a course along, " + std::to_string(w.corner->return_per_layer) +
         " in the return at its " + (w.corner->at_right ? "right" : "left") + " end, the courses interlocking at the corner)";
  }
  if (w.opening) {
    s += ", with a " + metres(w.opening->width) + " opening " + std::to_string(bw.opening_courses) +
         (bw.opening_courses == 1 ? " course" : " courses") + " high" +
         (w.opening->from_left ? "" : " in the middle");
  }
  if (bw.joint_max > 0 && (std::abs(bw.joint_max - w.joint_gap) > 5e-4 || std::abs(bw.joint_min - w.joint_gap) > 5e-4)) {
    s += "; head joints " + mm(bw.joint_min) + " to " + mm(bw.joint_max) + " so the courses close";
  }
  return s;
}

}  // namespace

Expected<Applied> expand_bonded(const Layout& layout_in, const primitives::Wall& w_in, const scene::Scene& scene) {
  const std::vector<const scene::Object*> pool = supply_pool(layout_in, scene, w_in);
  std::string type = w_in.object_type;
  if (type.empty()) {
    std::map<std::string, int> n;
    for (const auto* o : pool) {
      if (++n[o->type] > n[type] || type.empty()) type = o->type;
    }
  }
  if (type.empty()) return Error(ErrorCode::kInfeasible, "There are no bricks to take for the wall.").about(w_in.source);
  const Supply supply = sort_supply(pool, type, w_in.joint_gap);
  BondSizes sizes = sizes_of(supply);
  std::string note;
  auto w = wall_counts(w_in, supply.whole, note);
  if (!w) return w.error();
  if (w->bond == Bond::kStack && w->corner) w->bond = Bond::kRunning;  // a bonded corner is the point
  const scene::Object* lintel = nullptr;
  if (w->opening) {
    auto l = lintel_for(supply, *w->opening, sizes.width);
    if (!l) return l.error();
    lintel = *l;
    sizes.lintel = std::max(lintel->size.x(), lintel->size.y());
    sizes.lintel_courses = static_cast<int>(std::lround(lintel->size.z() / sizes.height));
  }
  // Without halves or closers in the supply, the bond is laid with cut sizes to count what it
  // needs, and refused below naming them.
  if (!sizes.half) sizes.half = (sizes.length - w->joint_gap) / 2;
  if (!sizes.closer) sizes.closer = (sizes.width - w->joint_gap) / 2;
  WallDesign d{w->bond, w->layers, w->per_layer, w->joint_gap, w->corner, w->opening};
  auto bw = lay_bond(d, sizes);
  if (!bw) return bw.error();
  // The objects for every piece, kind by kind.
  std::vector<const scene::Object*> objs;
  std::vector<int> kinds;
  std::map<PieceKind, bool> turn;
  for (PieceKind k : {PieceKind::kWhole, PieceKind::kHalf, PieceKind::kCloser}) {
    const int need = count_of(*bw, k);
    if (need == 0) continue;
    auto it = supply.by_kind.find(k);
    const int have = it == supply.by_kind.end() ? 0 : static_cast<int>(it->second.size());
    if (have < need) return Error(ErrorCode::kInfeasible, refuse_missing(*w, k, need, have, sizes, type)).about(w->source);
    turn[k] = it->second.front().turn;
    for (int i = 0; i < need; ++i) {
      objs.push_back(it->second[static_cast<std::size_t>(i)].object);
      kinds.push_back(static_cast<int>(k));
    }
  }
  if (lintel) {
    objs.push_back(lintel);
    kinds.push_back(static_cast<int>(PieceKind::kLintel));
    turn[PieceKind::kLintel] = lintel->size.y() > lintel->size.x();
  }
  std::string source = w->source;
  if (source.empty()) {
    source = supply_of_object(scene, objs.front()->name);
    for (const auto* o : objs) {
      if (supply_of_object(scene, o->name) != source) source.clear();
    }
  }
  const Along other = w->along == Along::kLeftRight ? Along::kFrontBack : Along::kLeftRight;
  std::vector<Option> options = {{pattern_of(*bw, sizes, w->along, turn), note}};
  if (w->along == Along::kLeftRight) {
    options.push_back({pattern_of(*bw, sizes, other, turn),
                       note + ", turned to run front to back so it fits on " + w->target});
  }
  const std::string summary = summary_of(*w, *bw, type, w->target, lintel ? lintel->name : "");
  const scene::Object* target = scene.find(w->target);
  const Surface s = top_surface(*target);
  const std::string too_big = "The wall does not fit on " + w->target + ": it needs " + metres(bw->ext_u) + " by " +
                              metres(bw->ext_v) + ", and " + w->target + " is only " + metres(2 * s.half_x) + " by " +
                              metres(2 * s.half_y) + ". Ask for fewer bricks a course, or build it on a larger table.";
  return lay(layout_in, scene, *w, objs, options, {"WALL", source, w->target, summary}, too_big, kinds);
}

}  // namespace mortar::plan::internal
