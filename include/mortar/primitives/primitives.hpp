#pragma once
// The primitive vocabulary (the paper's spatial commands), as typed values. The one
// definition of what is allowed is schema/primitives.schema.json; parse_program() validates
// against it, then against the scene, and fills in defaults.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mortar/core/diagnostics.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::primitives {

// Where an arrangement goes on its target (see the schema's "anchor").
enum class Anchor {
  kCenter, kLeftEdge, kRightEdge, kFrontEdge, kBackEdge,
  kFrontLeftCorner, kFrontRightCorner, kBackLeftCorner, kBackRightCorner,
  kLeftSide, kRightSide, kFrontSide, kBackSide,
};
std::string to_string(Anchor a);
std::optional<Anchor> anchor_from_string(std::string_view s);

enum class Along { kLeftRight, kFrontBack };
enum class Bond { kStack, kRunning, kEnglish, kFlemish };
std::string to_string(Bond b);
std::optional<Bond> bond_from_string(std::string_view s);

// An L-shaped wall: a return leg of `return_per_layer` bricks (the corner brick included) at
// one end, running toward the back; the courses interlock at the corner.
struct Corner {
  bool at_right = false;
  int return_per_layer = 2;
};

// A gap through the lower courses, the courses above carried on a lintel from the supply.
struct Opening {
  double width = 0.0;                // [m] clear width
  std::optional<double> height;      // [m] clear height (rounded up to whole courses)
  std::optional<double> from_left;   // [m] wall's left end to the opening; default centred
};

struct Selection {
  // kExcept: everything planned but `objects`; kLayer: course `layer` of the last wall (1 =
  // bottom, -1 = top); kColour: planned objects (else scene objects) of `colour`.
  // kPart: some of the planned objects: the `count` (or half) columns or towers nearest
  // `side` of the table they stand on, or the `count` (or half) placed first or last (`end`).
  enum class By { kAll, kTask, kObjects, kType, kExcept, kLayer, kColour, kPart };
  By by = By::kAll;
  std::string task;                  // WALL, GRID, … for kTask (and kLayer: which structure)
  std::vector<std::string> objects;  // for kObjects and kExcept
  std::string type;                  // for kType
  int layer = 0;                     // for kLayer
  std::string colour;                // for kColour; with another `by`, narrows it
  std::string side;                  // for kPart: left, right, front, back (of the target table)
  std::string end;                   // for kPart: first, last (in placement order)
  int count = 0;                     // for kPart: how many (0 with half)
  bool half = false;                 // for kPart: half of them
};

// Which objects to take, by what they are like (from whichever supply holds them).
struct Filter {
  std::string colour;
  std::string material;
  bool empty() const { return colour.empty() && material.empty(); }
};

// One axis of a stated position (CONTRACT §2): the layout's footprint extreme is `offset`
// in from that edge of the target; kCenter centres it on that axis (offset ignored).
enum class Edge { kLeft, kRight, kFront, kBack, kCenter };
std::string to_string(Edge e);
std::optional<Edge> edge_from_string(std::string_view s);
struct EdgeOffset {
  Edge edge = Edge::kCenter;
  double offset = 0.0;  // [m]
};
struct Position {
  std::optional<EdgeOffset> x;  // left | right | center
  std::optional<EdgeOffset> y;  // front | back | center
  bool empty() const { return !x && !y; }
};

// The layout next to another object, on `side` (a direction word), `gap` clear between.
struct Beside {
  std::string object;
  std::string side;
  std::optional<double> gap;  // [m]
};

// Common to every task primitive: where objects come from and where they go.
struct Task {
  std::string source;       // object the pieces are taken from ("" = any supply holding them)
  std::string target;       // object the arrangement stands on (may be the source: in place)
  std::string object_type;  // which kind to take ("" = the most common movable kind)
  Anchor anchor = Anchor::kCenter;
  std::vector<std::string> objects;  // explicit names to use, in order (STACK: bottom → top)
  Filter filter;                     // take objects with these attributes
  std::vector<std::string> exclude;  // names not to use (they stay where they stand)
  Position position;                 // overrides `anchor` on the axes it gives
  std::optional<Beside> beside;
  bool fit = true;  // the planner may turn or move the pattern to make it fit (and says so)
};

struct Wall : Task {
  int layers = 1;     // 0 = derive from height_m
  int per_layer = 1;  // 0 = derive from length_m
  Bond bond = Bond::kStack;
  double joint_gap = 0.0;  // [m] head joint between neighbours
  double bed_joint = 0.0;  // [m] between courses (the cell lays dry: only 0 is planned)
  Along along = Along::kLeftRight;
  std::optional<double> height_m;  // stated height: honoured or refused, never dropped
  std::optional<double> length_m;  // stated length
  std::optional<Corner> corner;
  std::optional<Opening> opening;
};

struct Grid : Task {
  int rows = 1;
  int columns = 1;
  double gap = 0.02;              // [m] clear gap between neighbours
  std::optional<double> pitch_m;  // [m] centre to centre; wins over gap when given
};

enum class Spacing { kEven, kFixed, kGap, kTouching };
struct Linear : Task {
  int count = 1;
  Spacing spacing_kind = Spacing::kEven;
  double spacing = 0.0;  // [m] centre to centre (kFixed)
  double gap = 0.0;      // [m] clear gap between neighbours (kGap)
  bool span_full = false;  // spread along the whole usable length of the target
  bool parallel = true;  // long sides side by side across the row
  Along along = Along::kLeftRight;
};

struct Stack : Task {
  int count = 1;                   // 0 = derive from height_m or objects
  std::optional<double> height_m;  // stated height
  std::string bottom;              // must be at the bottom (stays where it stands, if on target)
  std::string top;                 // must end on top
};

// An object an earlier task of the plan placed, named by its place in that task ("the last
// one", "the middle one") because the sentence that made it did not name it.
struct PlacedRef {
  std::string which;  // first, last, middle, left, right, front, back ("" = by index)
  int index = 0;      // 1 = the first one placed (with which == "")
  int back = 1;       // that many tasks before this one
};

struct Place : Task {
  int count = 0;
  std::string on_top_of;
  std::string next_to;
  std::string side;           // direction word, with next_to
  std::optional<double> gap;  // [m] with next_to
  std::optional<PlacedRef> on_top_of_placed;  // instead of on_top_of
  std::optional<PlacedRef> next_to_placed;    // instead of next_to
};

// Builds on a standing wall, tower or row: recognises it from any of its objects and
// continues it, leaving its objects where they are. Zero/empty = not said.
struct Continue {
  std::string structure;  // any object of the existing structure
  int add_layers = 0;
  int add_count = 0;
  int to_layers = 0;
  int to_count = 0;
  std::optional<double> to_height_m;
  std::optional<double> add_height_m;  // "20 cm taller": turned into courses or objects
  // Which end of a row or wall grows ("on the left", "at each end"): left, right, front, back or
  // both; empty: the far end (right or back), or the other one when only that one has room.
  std::string end;
  std::string object_type;
  std::string source;
  Filter filter;
};

// A question about the plan or the scene, answered in words; the plan is unchanged.
enum class Ask { kRoomForMore, kHeight, kCount, kRemaining, kFits, kReach, kWhich,
                 kColour, kSize, kWhere, kExists, kContents, kLayers };
std::string to_string(Ask a);
std::optional<Ask> ask_from_string(std::string_view s);
struct Query {
  Ask ask = Ask::kCount;
  std::optional<Selection> about;  // a name arrives as {by: objects, objects: [name]}
  std::string on;                  // only what stands on this ("what's on the shelf")
  int layers = 0;                  // "room for another course": how many
  int count = 0;
};

// A shift of a whole arrangement from where it would go: "10 cm further back".
struct Shift {
  std::string direction;   // a direction word in the target's frame (compass words: the world's)
  double magnitude = 0.0;  // [m]
};

// Builds the scene's target structure (its building model, docs/SCENE.md) on `target`: each
// element by an object of matching type and size from the supply, bottom course first. The
// footprint goes where `anchor`/`position` say (centred by default), then `shifts` move it.
struct BuildModel : Task {
  int courses = 0;                 // only the first (lowest) N courses; 0 = all of them
  std::vector<Shift> shifts;       // in the target's frame, after the footprint is placed
  double size_tolerance = 0.005;   // [m] an object matches an element when every extent is this close
};

struct Move {
  Selection selection;
  std::string direction;  // a direction word; "" when toward/away_from is used
  std::string toward;
  std::string away_from;
  double magnitude = 0.0;  // [m]
  std::string amount;      // the vague word it came from, if any
  std::string frame;       // "" = the default: what the selection stands on
};

struct Rotate {
  Selection selection;
  double angle = 0.0;  // [rad], counter-clockwise seen from above
  bool group_pivot = false;
};

struct Align {
  Selection selection;
  std::string to;  // left_edge, right_edge, front_edge, back_edge, center, center_x, center_y
  std::string of;  // "" = what the selection stands on
};

struct Undo {
  int steps = 1;
};

struct Reset {};

// Objects along an arc of a circle (a curved row or wall, or a full ring), each tangent to the
// curve. Any two of count, radius and angle fix the third; 0 / nullopt = not said.
struct Arc : Task {
  int count = 0;                    // objects in each course
  int layers = 1;
  std::optional<double> radius_m;   // [m] circle through the objects' centres
  std::optional<double> angle_deg;  // [deg] the arc's turn; 360 = a ring
  bool wall = true;                 // wall: tapered joints; row: a clear gap at the nearest corners
  std::optional<double> joint_gap;  // [m] wall: head joint at mid-thickness (default: the tightest)
  double gap = 0.02;                // [m] row: clear gap at the nearest corners
  Bond bond = Bond::kStack;
  std::string opens = "backward";   // side of the arc its centre lies on (target frame)
};

// Stepped structures: a pyramid, stairs, a wall with a racked-back end.
enum class StepShape { kPyramid, kStairs, kRackedEnd };
struct Stepped : Task {
  StepShape shape = StepShape::kPyramid;
  int base = 0;    // objects in the bottom course (pyramid, racked end); 0 = from count
  int steps = 0;   // stairs; 0 = from count
  int layers = 0;  // 0 = to the apex (pyramid)
  int count = 0;   // total objects, when said
  double joint_gap = 0.0;  // [m]
  Along along = Along::kLeftRight;
  bool reverse = false;  // stairs climb toward -u; the racked end is the +u end
};
std::string to_string(StepShape s);

using Primitive = std::variant<Wall, Grid, Linear, Stack, Place, Move, Rotate, Align, Undo, Reset,
                               Continue, Query, BuildModel, Arc, Stepped>;

struct Program {
  std::vector<Primitive> items;
  nlohmann::json normalized;  // the program as JSON with every default filled in
};

// The schema document (compiled in from schema/primitives.schema.json).
const nlohmann::json& schema();
const std::string& schema_text();

// Validates `j` against the schema and the scene (every name must exist) and returns the
// typed program; on failure, every problem is in `diag` (paths under "primitives").
std::optional<Program> parse_program(const nlohmann::json& j, const scene::Scene& scene,
                                     Diagnostics& diag);

// The program as JSON (every default filled in): what parse_program() puts in `normalized`,
// and how a typed program built elsewhere (the interpreter) reaches files, the CLI and logs.
nlohmann::json to_json(const Primitive& p);
nlohmann::json to_json(const std::vector<Primitive>& items);
// A typed program with its JSON filled in.
Program make_program(std::vector<Primitive> items);

// Metres for a vague amount word (tiny, slightly, a_bit, somewhat, a_lot).
std::optional<double> amount_to_metres(std::string_view amount);

// "WALL", "MOVE", … of a primitive.
std::string op_name(const Primitive& p);
// True for primitives that create placements (WALL, GRID, LINEAR, STACK, PLACE, CONTINUE, BUILD_MODEL).
bool is_task(const Primitive& p);

// One operation of the vocabulary: what the words are, what kind it is, where it lives.
enum class OpKind { kTask, kRefinement, kQuery, kControl };
struct Operation {
  std::string name;                // WALL, …: the "op" of the schema
  std::vector<std::string> nouns;  // what a user calls the result ("wall", "course", …)
  std::vector<std::string> verbs;  // what a user says to ask for it ("build", "lay", …)
  OpKind kind = OpKind::kTask;
  std::string schema_def;          // its entry under the schema's $defs
  std::string expander;            // where the planner turns it into placements
};
// The table of operations, one row per op, in the order of the Primitive variant.
const std::vector<Operation>& operations();
const Operation* find_operation(std::string_view name);

}  // namespace mortar::primitives
