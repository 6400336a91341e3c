#pragma once
// Private helpers of the export module: fixed-precision numbers, ASCII text for program
// comments, names for KRL, and the shared view of a plan as a list of moves.
#include <string>
#include <string_view>
#include <vector>

#include "mortar/export/export.hpp"

namespace mortar::robot_program::internal {

// Decimals written to files: KRL points [mm] and angles [deg]; JSON/CSV [m] and [deg].
inline constexpr int kMmDecimals = 4;
inline constexpr int kDegDecimals = 5;
inline constexpr int kMDecimals = 7;

// `v` with exactly `decimals` decimals; never "-0.000".
std::string fixed(double v, int decimals);
// Text safe in a program comment: printable ASCII only (others become '?'); no line breaks.
std::string ascii(std::string_view text);
// True when `text` holds a character outside printable ASCII.
bool has_non_ascii(std::string_view text);
// The stem of a path ("examples/scenes/brick_wall.json" → "brick_wall").
std::string stem(std::string_view path);
// A legal KRL name made from `text` (letters, digits, '_'; not a digit first; ≤ 24 characters).
std::string krl_name_from(std::string_view text);
// "" when `name` is an identifier of at most `limit` letters, digits or '_', a letter first
// (RAPID: 32; URScript: no limit given, 0), else what is wrong with it.
std::string identifier_problem(std::string_view name, std::size_t limit, std::string_view language);
// The numbers of a bracketed aggregate, in order ("[[1,2,3],[1,0,0,0]]" → 1 2 3 1 0 0 0): what
// the RAPID and URScript readers take from a robtarget, pose or joint list.
std::vector<double> numbers_in(const std::string& text);
// "" when `name` is a legal KRL name, else what is wrong with it.
std::string krl_name_problem(std::string_view name);

// The KRL point name of motion `index` (0-based): XP1, XP2, …
inline std::string point_name(std::size_t index) { return "XP" + std::to_string(index + 1); }
// The home position's point name (a name of our own: XHOME is the controller's global one).
inline constexpr const char* kHomeName = "XMORTAR_HOME";

// How the robot gets to each motion's pose.
enum class MoveKind { kPtp, kLin };
std::string to_string(MoveKind k);

// One move of the exported program: to motion `index` of the plan, from the pose before it.
struct Move {
  std::size_t index = 0;
  MoveKind kind = MoveKind::kLin;
  bool blended = false;       // passing point: $APO.CDIS blending
  bool gripper_after = false; // the gripper acts at this point (exact stop, then $OUT)
};
// The moves of a plan, in order, one per motion: PTP for the two travels (transfer to the place,
// and approach: back to above the next pick), LIN for the short moves at either end (descend,
// grasp, lift, release). A straight line from a place back to the supply would pass the A1
// axis, where the arm has to change its configuration, which no LIN move can do.
std::vector<Move> moves_of(const session::Plan& plan);

// One point the exported program (KRL, CSV waypoints) moves to, in order after starting at home.
// When the plan has a timed, collision-checked trajectory (mortar::execute), there is one point
// per trajectory segment, at the segment's end configuration: PTP for the joint-space moves, LIN
// for the straight lines, and a LIN that stays where it is for the gripper's dwells (the gripper
// acts after it); the last move home is PTP to kHomeName. A point the trajectory passes through a
// blend is blended with that blend's radius (the one its checks tested); a point where it stops
// is exact. Without a trajectory, one point per keyframe (moves_of()).
struct ProgramPoint {
  std::string name;              // XP1, …, or kHomeName for the move home
  MoveKind kind = MoveKind::kLin;
  bool blended = false;
  double blend = 0.0;            // [m] the blend radius (trajectory points; 0 when exact)
  // [m/s] the TCP speed cap of the reduced-speed zone the move to this point passes; 0: none
  double max_tcp_speed = 0.0;
  std::string zone;              // that zone's name
  bool gripper_after = false;    // exact stop, then the gripper acts
  bool gripper_closed = false;   // the gripper at this point (after it acts)
  // [m] the gap between the jaws after it acts, where less than fully open (the jaws open only
  // as far as the object needs, docs/ROBOTS.md); 0: fully open, or closed on a wider object
  double jaw_gap = 0.0;
  bool home = false;             // the move home (to the E6AXIS kHomeName)
  int placement = -1;            // index into the layout; −1 for the move home
  std::string object;
  std::string step;              // the trajectory segment's kind, or the keyframe's step
  int keyframe = -1;             // the plan motion (0-based) that stands at this point, if any
  robot::Joints joints{};
  Pose X_W_tcp = Pose::Identity();
};
// What the gripper does after a point, in words for a program's comment: "close the gripper",
// "open the gripper", with the jaws' gap where it is not fully open ("… to 70 mm between the jaws").
std::string gripper_words(const ProgramPoint& p);

struct ProgramPoints {
  bool follows_trajectory = false;
  std::vector<ProgramPoint> points;
};
ProgramPoints program_points(const ExportInput& in);
// True when a trajectory segment of this kind finishes a keyframe's step (the transfer is
// finished by the final descent, "place").
bool segment_ends_step(execute::SegmentKind k, plan::Step step);

}  // namespace mortar::robot_program::internal
