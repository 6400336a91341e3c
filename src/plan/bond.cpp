#include "bond.hpp"

#include <algorithm>
#include <cmath>

#include "mortar/core/pose.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Bond;

std::string mm(double m) { return std::to_string(static_cast<int>(std::lround(m * 1000))) + " mm"; }
std::string cm_m(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

// One piece along a course: its length along the wall; `leaves` 2 for a stretcher of a wall
// one brick length thick (a brick in the front leaf and one in the back).
struct Run {
  PieceKind kind;
  double len;
  bool across;
  int leaves = 1;
};

struct Laid {
  Run run;
  double u;  // centre
};

// The pieces `head`, `unit` × f, `tail` (or `tail_alt` when it closes better) laid from 0 to
// `s`, with the head joint nearest `joint` that closes the course exactly, no further from it
// than kJointAdjust. Fails when no count of units closes the course.
struct Closed {
  std::vector<Laid> laid;
  double joint = 0.0;
};
std::optional<Closed> close_course(double s, const std::vector<Run>& head, const std::vector<Run>& unit,
                                   const std::vector<std::vector<Run>>& tails, double joint) {
  std::optional<Closed> best;
  double best_dev = 1e9;
  if (s <= 1e-9) return Closed{};
  double unit_len = 0.0;
  for (const auto& r : unit) unit_len += r.len;
  const int most = unit_len > 0 ? static_cast<int>(s / unit_len) + 2 : 0;
  for (int f = 0; f <= most; ++f) {
    for (const auto& tail : tails) {
      std::vector<Run> runs = head;
      for (int i = 0; i < f; ++i) runs.insert(runs.end(), unit.begin(), unit.end());
      runs.insert(runs.end(), tail.begin(), tail.end());
      if (runs.empty()) continue;
      double sum = 0.0;
      for (const auto& r : runs) sum += r.len;
      const std::size_t gaps = runs.size() - 1;
      const double j = gaps ? (s - sum) / static_cast<double>(gaps) : joint;
      const double dev = gaps ? std::abs(j - joint) : std::abs(s - sum);
      if (j < -1e-9 || dev > kJointAdjust + 1e-9 || dev >= best_dev - 1e-12) continue;
      best_dev = dev;
      Closed c{{}, gaps ? j : joint};
      double u = 0.0;
      const double spread = gaps ? j : 0.0;
      for (const auto& r : runs) {
        c.laid.push_back({r, u + r.len / 2});
        u += r.len + spread;
      }
      best = std::move(c);
    }
  }
  return best;
}

struct Course {
  std::vector<Laid> laid;  // u from the wall's start
};

// Adds a segment's pieces to the wall: u offset (or mirrored from `u_end`), v of the course.
struct Builder {
  BondedWall wall;
  double ext_v = 0.0;
  double width = 0.0;
  bool have_joint = false;

  // A wall of bricks `brick_width` wide, `thickness` thick, whose footprint is ext_u × ext_v.
  static Builder of(double brick_width, double thickness, double ext_u, double footprint_v) {
    Builder b;
    b.width = brick_width;
    b.ext_v = thickness;
    b.wall.ext_u = ext_u;
    b.wall.ext_v = footprint_v;
    return b;
  }

  void note_joint(double j, std::size_t pieces) {
    if (pieces < 2) return;
    if (!have_joint) wall.joint_min = wall.joint_max = j;
    wall.joint_min = std::min(wall.joint_min, j);
    wall.joint_max = std::max(wall.joint_max, j);
    have_joint = true;
  }
  // A course segment along the main leg: from `u0` forward, or back from `u0` when `mirror`.
  void add_along(const Closed& c, double u0, bool mirror, int course) {
    note_joint(c.joint, c.laid.size());
    for (const auto& l : c.laid) {
      const double u = mirror ? u0 - l.u : u0 + l.u;
      if (l.run.leaves == 2) {
        wall.pieces.push_back({l.run.kind, u, width / 2, l.run.across, course, 1});
        wall.pieces.push_back({l.run.kind, u, ext_v - width / 2, l.run.across, course, 1});
      } else {
        wall.pieces.push_back({l.run.kind, u, l.run.across ? ext_v / 2 : width / 2, l.run.across, course, 1});
      }
    }
  }
};

std::string bond_name(Bond b) {
  switch (b) {
    case Bond::kRunning: return "running bond";
    case Bond::kEnglish: return "English bond";
    case Bond::kFlemish: return "Flemish bond";
    case Bond::kStack: break;
  }
  return "stack bond";
}

Error cannot_close(const WallDesign& d, const BondSizes& s, double len, const std::string& where) {
  return Error(ErrorCode::kInfeasible,
               "The " + bond_name(d.bond) + " cannot close " + where + " (" + cm_m(len) + ") with the bricks there are (" +
                   mm(s.length) + " long" + (s.half ? ", halves " + mm(*s.half) : std::string()) + ") and " +
                   mm(d.joint) + " head joints, even opening or closing the joints by " + mm(kJointAdjust) +
                   ". Change the opening's width or place, or the wall's length.");
}

// Running or stack bond, single leaf, optionally with an opening and its lintel.
Expected<BondedWall> lay_stretchers(const WallDesign& d, const BondSizes& s) {
  const double len = course_length(d, s);
  Builder b = Builder::of(s.width, s.width, len, s.width);
  const Run whole{PieceKind::kWhole, s.length, false};
  const bool running = d.bond == Bond::kRunning;
  std::vector<Run> half_run;
  if (s.half) half_run.push_back({PieceKind::kHalf, *s.half, false});
  // A course's pieces from a wall end: in running bond every other course starts with a half.
  auto head_for = [&](int k) { return running && k % 2 == 1 ? half_run : std::vector<Run>{}; };
  int open_from = -1, open_to = -1, lintel_to = -1;
  double xa = 0, xb = 0, bearing = 0;
  if (d.opening) {
    const auto& o = *d.opening;
    const int m = s.lintel_courses;
    const int k_o = o.height ? static_cast<int>(std::ceil(*o.height / s.height - 1e-6)) : d.layers - m - 1;
    if (k_o < 1 || k_o + m > d.layers) {
      const int need = (o.height ? std::max(k_o, 1) : 1) + m + (o.height ? 0 : 1);
      return Error(ErrorCode::kInfeasible,
                   "An opening " + std::string(o.height ? cm_m(*o.height) + " high " : "") + "under a lintel " +
                       std::to_string(m) + (m == 1 ? " course" : " courses") + " high needs a wall of at least " +
                       std::to_string(need) + " courses, and this one has " + std::to_string(d.layers) +
                       ". Ask for more courses or a lower opening.");
    }
    xa = o.from_left ? *o.from_left : (len - o.width) / 2;
    xb = xa + o.width;
    if (xa <= 1e-9 || xb >= len - 1e-9) {
      return Error(ErrorCode::kInfeasible, "A " + cm_m(o.width) + " opening" +
                                               (o.from_left ? " " + cm_m(*o.from_left) + " from the left end" : std::string()) +
                                               " does not fit in a wall " + cm_m(len) +
                                               " long. Ask for a longer wall or a narrower opening.");
    }
    if (!s.lintel) {
      return Error(ErrorCode::kInternal, "An opening needs a lintel's length.");
    }
    bearing = (*s.lintel - o.width) / 2;
    if (xa - bearing < -1e-9 || xb + bearing > len + 1e-9) {
      return Error(ErrorCode::kInfeasible, "The lintel (" + cm_m(*s.lintel) + ") is longer than the wall (" + cm_m(len) +
                                               ") can carry around the opening. Ask for a longer wall.");
    }
    open_from = 0;
    open_to = k_o;
    lintel_to = k_o + m;
    b.wall.opening_courses = k_o;
    b.wall.pieces.push_back({PieceKind::kLintel, (xa + xb) / 2, s.width / 2, false, k_o, m});
  }
  const std::vector<std::vector<Run>> free_end = {{}, half_run};
  for (int k = 0; k < d.layers; ++k) {
    const auto head = head_for(k);
    if (k >= open_from && k < lintel_to) {
      // Two piers: from each wall end to the jamb (or to the lintel's end), closed by a whole
      // or a half brick there.
      // a jamb is a free face; beside the lintel a head joint separates it from the bricks
      const double gap_a = k < open_to ? xa : xa - bearing - d.joint;
      const double gap_b = k < open_to ? xb : xb + bearing + d.joint;
      const std::string where = k < open_to ? "the piers beside the opening" : "the courses beside the lintel";
      auto left = close_course(gap_a, head, {whole}, free_end, d.joint);
      auto right = close_course(len - gap_b, head, {whole}, free_end, d.joint);
      if (!left) return cannot_close(d, s, gap_a, where);
      if (!right) return cannot_close(d, s, len - gap_b, where);
      b.add_along(*left, 0.0, false, k);
      b.add_along(*right, len, true, k);
      continue;
    }
    auto c = close_course(len, head, {whole}, {head}, d.joint);
    if (!c) return cannot_close(d, s, len, "a course");
    b.add_along(*c, 0.0, false, k);
  }
  return b.wall;
}

// Running bond round an L: in alternate courses each leg runs through the corner and the
// other butts against it; the free ends close with halves in alternate courses.
Expected<BondedWall> lay_corner(const WallDesign& d, const BondSizes& s) {
  const double len_u = course_length(d, s);
  WallDesign ret = d;
  ret.per_layer = d.corner->return_per_layer;
  const double len_v = course_length(ret, s);
  Builder b = Builder::of(s.width, s.width, len_u, len_v);
  const Run whole{PieceKind::kWhole, s.length, false};
  const std::vector<Run> half_run = {{PieceKind::kHalf, *s.half, false}};
  const double butt = s.width + d.joint;  // where the leg that does not run through starts
  const bool right = d.corner->at_right;
  for (int k = 0; k < d.layers; ++k) {
    const bool main_through = k % 2 == 0;
    // The main leg, from the corner.
    const double main_len = main_through ? len_u : len_u - butt;
    auto m = close_course(main_len, {}, {whole}, {main_through ? std::vector<Run>{} : half_run}, d.joint);
    if (!m) return cannot_close(d, s, main_len, "the wall's main leg");
    const double start = main_through ? 0.0 : butt;
    b.add_along(*m, right ? len_u - start : start, right, k);
    // The return leg, toward the back.
    const double ret_len = main_through ? len_v - butt : len_v;
    auto r = close_course(ret_len, {}, {whole}, {main_through ? half_run : std::vector<Run>{}}, d.joint);
    if (!r) return cannot_close(d, s, ret_len, "the return leg");
    b.note_joint(r->joint, r->laid.size());
    const double v0 = main_through ? butt : 0.0;
    for (const auto& l : r->laid) {
      b.wall.pieces.push_back({l.run.kind, right ? len_u - s.width / 2 : s.width / 2, v0 + l.u, true, k, 1});
    }
  }
  return b.wall;
}

// English and Flemish bond: a wall one brick length thick, headers across it, queen closers
// after the end headers so the joints lap a quarter brick.
Expected<BondedWall> lay_headers(const WallDesign& d, const BondSizes& s) {
  if (s.length < 2 * s.width - 1e-9) {
    return Error(ErrorCode::kInfeasible, bond_name(d.bond) + " needs bricks at least twice as long as they are wide; these are " +
                                             mm(s.length) + " by " + mm(s.width) + ". Use running or stack bond.");
  }
  const double len = course_length(d, s);
  Builder b = Builder::of(s.width, s.length, len, s.length);
  const Run stretcher{PieceKind::kWhole, s.length, false, 2};
  const Run header{PieceKind::kWhole, s.width, true};
  const Run closer{PieceKind::kCloser, *s.closer, true};
  for (int k = 0; k < d.layers; ++k) {
    std::optional<Closed> c;
    if (d.bond == Bond::kEnglish) {
      c = k % 2 == 0 ? close_course(len, {}, {stretcher}, {{}}, d.joint)
                     : close_course(len, {header, closer}, {header}, {{closer, header}}, d.joint);
    } else {
      c = k % 2 == 0 ? close_course(len, {header}, {stretcher, header}, {{}}, d.joint)
                     : close_course(len, {header, closer, header}, {stretcher, header}, {{closer, header}}, d.joint);
    }
    if (!c) return cannot_close(d, s, len, "a course");
    b.add_along(*c, 0.0, false, k);
  }
  return b.wall;
}

}  // namespace

std::string to_string(PieceKind k) {
  switch (k) {
    case PieceKind::kHalf: return "half brick";
    case PieceKind::kCloser: return "queen closer";
    case PieceKind::kLintel: return "lintel";
    case PieceKind::kWhole: break;
  }
  return "brick";
}

double course_length(const WallDesign& d, const BondSizes& s) {
  const int n = std::max(d.per_layer, 1);
  if (d.bond == Bond::kFlemish) return n * (s.length + s.width + 2 * d.joint) + s.width;
  return n * (s.length + d.joint) - d.joint;
}

int count_of(const BondedWall& w, PieceKind k) {
  return static_cast<int>(std::count_if(w.pieces.begin(), w.pieces.end(), [&](const Piece& p) { return p.kind == k; }));
}

Expected<BondedWall> lay_bond(const WallDesign& d, const BondSizes& s) {
  const bool headers = d.bond == Bond::kEnglish || d.bond == Bond::kFlemish;
  if (d.corner && d.bond != Bond::kRunning) {
    return Error(ErrorCode::kInfeasible, "A bonded corner is laid in running bond; ask for running bond, or leave out the corner.");
  }
  if (d.corner && d.opening) {
    return Error(ErrorCode::kInfeasible, "An L-shaped wall with an opening is more than I can lay yet: ask for the corner or the opening.");
  }
  if (d.opening && headers) {
    return Error(ErrorCode::kInfeasible, "An opening is laid in running or stack bond only; ask for one of those, or leave out the opening.");
  }
  if (d.bond == Bond::kEnglish && d.per_layer < 2) {
    return Error(ErrorCode::kInfeasible, "English bond needs at least 2 bricks a course. Ask for more.");
  }
  if (d.corner) return lay_corner(d, s);
  if (headers) return lay_headers(d, s);
  return lay_stretchers(d, s);
}

}  // namespace mortar::plan::internal
