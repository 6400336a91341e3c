#pragma once
// Masonry bonds as masons lay them: the pieces of every course (whole bricks, half bricks,
// queen closers, a lintel) with their places in the wall's own frame, so that no course
// overhangs the one below. Pure geometry: which scene objects fill the pieces is masonry.cpp's.
#include <optional>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/primitives/primitives.hpp"

namespace mortar::plan::internal {

enum class PieceKind { kWhole = 0, kHalf = 1, kCloser = 2, kLintel = 3 };
std::string to_string(PieceKind k);

// One piece in the wall's frame: u along the wall from its start (the left end, or the outer
// corner of an L), v across it (toward the back), both of its centre; `across` when its
// length runs across the wall (a header, a closer, a return leg's brick).
struct Piece {
  PieceKind kind = PieceKind::kWhole;
  double u = 0.0, v = 0.0;  // [m]
  bool across = false;
  int course = 0;           // 0 = bottom
  int courses = 1;          // how many courses high it stands (a lintel may stand more)
};

// Sizes of what the supply offers, along the wall (length), across it (width) and up.
struct BondSizes {
  double length = 0.215, width = 0.1025, height = 0.065;  // a whole brick [m]
  std::optional<double> half;     // [m] a half brick's length, when the supply has halves
  std::optional<double> closer;   // [m] a queen closer's width, when the supply has closers
  std::optional<double> lintel;   // [m] the shortest lintel long enough, when asked for
  int lintel_courses = 1;         // whole courses the lintel stands
};

struct WallDesign {
  primitives::Bond bond = primitives::Bond::kRunning;
  int layers = 1;
  int per_layer = 1;
  double joint = 0.0;  // [m] head joint asked
  std::optional<primitives::Corner> corner;
  std::optional<primitives::Opening> opening;
};

struct BondedWall {
  std::vector<Piece> pieces;  // bottom course first, each course from the start
  double ext_u = 0.0, ext_v = 0.0;  // [m] footprint along and across (v from 0 to ext_v)
  double joint_min = 0.0, joint_max = 0.0;  // [m] the head joints as laid
  int opening_courses = 0;                  // courses the opening spans
};

// The largest change from the asked head joint the courses may make to close exactly [m].
constexpr double kJointAdjust = 0.005;
// The least bearing a lintel needs on each side of the opening [m].
constexpr double kMinBearing = 0.1;

// The wall's pieces, or a sentence saying why the bond cannot be laid with these sizes.
Expected<BondedWall> lay_bond(const WallDesign& d, const BondSizes& s);

// The length of a straight course of the bond [m].
double course_length(const WallDesign& d, const BondSizes& s);

// How many pieces of each kind the design needs (a first pass without the lintel's length).
int count_of(const BondedWall& w, PieceKind k);

}  // namespace mortar::plan::internal
