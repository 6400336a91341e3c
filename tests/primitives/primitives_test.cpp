// Verifies the primitive vocabulary against schema/primitives.schema.json and the scene: valid
// programs parse with defaults filled in; coordinates, unknown names and out-of-range values
// are refused with plain words.
#include "mortar/primitives/primitives.hpp"

#include <gtest/gtest.h>

#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::primitives {
namespace {

using nlohmann::json;

scene::Scene brick_scene() { return mortar::testing::load_example("brick_wall.json"); }

std::string problems(const std::string& program) {
  Diagnostics d;
  auto p = parse_program(json::parse(program), brick_scene(), d);
  EXPECT_FALSE(p) << "accepted: " << program;
  return d.joined();
}

TEST(Primitives, SchemaIsCompiledIn) {
  EXPECT_EQ(schema()["title"], "mortar spatial primitives");
  EXPECT_TRUE(schema()["$defs"].contains("WALL"));
}

TEST(Primitives, PaperWallParsesWithDefaults) {
  Diagnostics d;
  auto p = parse_program(json::parse(R"([{"op": "WALL", "source": "Table_1", "target": "Table_2",
                                          "layers": 3, "per_layer": 3}])"), brick_scene(), d);
  ASSERT_TRUE(p) << d.joined();
  const auto& w = std::get<Wall>(p->items[0]);
  EXPECT_EQ(w.layers, 3);
  EXPECT_EQ(w.per_layer, 3);
  EXPECT_EQ(w.anchor, Anchor::kCenter);
  EXPECT_EQ(p->normalized[0]["bond"], "stack");
  EXPECT_EQ(p->normalized[0]["approach"], "z_down");
}

TEST(Primitives, MoveWithVagueAmount) {
  Diagnostics d;
  auto p = parse_program(json::parse(R"([{"op": "OFFSET", "selection": {"by": "type", "type": "brick"},
                                          "direction": "left", "amount": "slightly"}])"), brick_scene(), d);
  ASSERT_TRUE(p) << d.joined();
  const auto& m = std::get<Move>(p->items[0]);
  EXPECT_DOUBLE_EQ(m.magnitude, 0.02);
  EXPECT_EQ(p->normalized[0]["op"], "MOVE");
}

TEST(Primitives, RefusesSmuggledCoordinates) {
  EXPECT_NE(problems(R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "left", "magnitude_m": 0.1,
                          "x": 5}])").find("primitives[0].x: is not a field of this primitive"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "layers": 3, "per_layer": 3,
                          "xyz": [1, 2, 3]}])").find("primitives[0].xyz: is not a field"), std::string::npos);
  // A position is edges and offsets, never coordinates.
  EXPECT_NE(problems(R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "layers": 3, "per_layer": 3,
                          "position": [1, 2, 3]}])").find("primitives[0].position: must be an object"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "WALL", "target": "Table_2", "layers": 1, "per_layer": 3,
                          "position": {"x": {"edge": "left", "x_m": 0.3}}}])").find("position.x.x_m: is not a field"),
            std::string::npos);
  EXPECT_NE(problems(R"([{"op": "PLACE", "objects": ["brick_1"], "target": "x=5"}])")
                .find("is not an object name"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "GOTO", "xyz": [5, 0, 0]}])").find("\"GOTO\" is not a primitive"), std::string::npos);
}

TEST(Primitives, RefusesUnknownNamesAndBadValues) {
  EXPECT_NE(problems(R"([{"op": "WALL", "source": "Table_1", "target": "Table_5", "layers": 3, "per_layer": 3}])")
                .find("primitives[0].target: \"Table_5\" is not an object in the scene"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "layers": 0, "per_layer": 3}])")
                .find("primitives[0].layers: is 0; it must be at least 1"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "left"}])")
                .find("a move needs a magnitude_m"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "MOVE", "selection": {"by": "all"}, "direction": "north", "frame": "Table_2",
                          "magnitude_m": 0.1}])").find("compass word"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "MOVE", "selection": {"by": "task"}, "direction": "left", "magnitude_m": 0.1}])")
                .find("selection.task: is missing"), std::string::npos);
  EXPECT_NE(problems(R"({"op": "UNDO"})").find("primitives: must be a list"), std::string::npos);
  EXPECT_NE(problems(R"([])").find("at least 1"), std::string::npos);
}

// Every v2 field survives JSON → typed → JSON, so a typed program built by the interpreter
// reaches files and the CLI with nothing lost.
TEST(PrimitivesV2, TaskFieldsRoundTrip) {
  Diagnostics d;
  const json in = json::parse(R"([
    {"op": "WALL", "target": "Table_2", "height_m": 0.3, "length_m": 0.9, "filter": {"colour": "red"},
     "exclude": ["brick_9"], "position": {"x": {"edge": "left", "offset_m": 0.15}, "y": {"edge": "back", "offset_m": 0}},
     "fit": false},
    {"op": "GRID", "source": "Table_1", "target": "Table_1", "rows": 2, "columns": 2, "pitch_m": 0.3},
    {"op": "LINEAR", "target": "Table_2", "objects": ["brick_1", "brick_2"], "spacing": "gap", "gap_m": 0.05,
     "span": "full", "beside": {"object": "brick_5", "side": "left", "gap_m": 0.1}},
    {"op": "STACK", "target": "Table_2", "height_m": 0.4, "bottom": "brick_1", "top": "brick_2"},
    {"op": "PLACE", "objects": ["brick_3"], "next_to": "brick_4", "side": "right", "gap_m": 0.03}])");
  auto p = parse_program(in, brick_scene(), d);
  ASSERT_TRUE(p) << d.joined();
  const auto& w = std::get<Wall>(p->items[0]);
  EXPECT_EQ(w.layers, 0);  // derived from the height by the planner
  EXPECT_DOUBLE_EQ(*w.height_m, 0.3);
  EXPECT_DOUBLE_EQ(*w.length_m, 0.9);
  EXPECT_TRUE(w.source.empty());
  EXPECT_EQ(w.filter.colour, "red");
  EXPECT_EQ(w.exclude, std::vector<std::string>{"brick_9"});
  EXPECT_EQ(w.position.x->edge, Edge::kLeft);
  EXPECT_DOUBLE_EQ(w.position.x->offset, 0.15);
  EXPECT_EQ(w.position.y->edge, Edge::kBack);
  EXPECT_FALSE(w.fit);
  EXPECT_DOUBLE_EQ(*std::get<Grid>(p->items[1]).pitch_m, 0.3);
  EXPECT_EQ(std::get<Grid>(p->items[1]).source, std::get<Grid>(p->items[1]).target);  // in place
  const auto& l = std::get<Linear>(p->items[2]);
  EXPECT_EQ(l.count, 2);
  EXPECT_EQ(l.spacing_kind, Spacing::kGap);
  EXPECT_TRUE(l.span_full);
  EXPECT_EQ(l.beside->object, "brick_5");
  EXPECT_DOUBLE_EQ(*l.beside->gap, 0.1);
  const auto& s = std::get<Stack>(p->items[3]);
  EXPECT_EQ(s.count, 0);
  EXPECT_EQ(s.bottom, "brick_1");
  EXPECT_EQ(s.top, "brick_2");
  EXPECT_DOUBLE_EQ(*std::get<Place>(p->items[4]).gap, 0.03);
  // typed → JSON → typed gives the same JSON again.
  Diagnostics d2;
  auto again = parse_program(to_json(p->items), brick_scene(), d2);
  ASSERT_TRUE(again) << d2.joined();
  EXPECT_EQ(again->normalized, p->normalized);
  EXPECT_EQ(make_program(p->items).normalized, p->normalized);
}

TEST(PrimitivesV2, ContinueQueryAndSelections) {
  Diagnostics d;
  auto p = parse_program(json::parse(R"([
    {"op": "CONTINUE", "structure": "brick_1", "add_layers": 2, "filter": {"material": "clay"}},
    {"op": "QUERY", "ask": "room_for_more", "about": "brick_1", "layers": 1},
    {"op": "QUERY", "ask": "which", "about": {"by": "colour", "colour": "red"}},
    {"op": "MOVE", "selection": {"by": "except", "objects": ["brick_1"]}, "direction": "left", "magnitude_m": 0.1},
    {"op": "ROTATE", "selection": {"by": "layer", "layer": -1}, "angle_deg": 90}])"), brick_scene(), d);
  ASSERT_TRUE(p) << d.joined();
  const auto& c = std::get<Continue>(p->items[0]);
  EXPECT_EQ(c.structure, "brick_1");
  EXPECT_EQ(c.add_layers, 2);
  EXPECT_EQ(c.filter.material, "clay");
  const auto& q = std::get<Query>(p->items[1]);
  EXPECT_EQ(q.ask, Ask::kRoomForMore);
  EXPECT_EQ(q.about->by, Selection::By::kObjects);
  EXPECT_EQ(q.about->objects, std::vector<std::string>{"brick_1"});
  EXPECT_EQ(std::get<Query>(p->items[2]).about->colour, "red");
  EXPECT_EQ(std::get<Move>(p->items[3]).selection.by, Selection::By::kExcept);
  EXPECT_EQ(std::get<Rotate>(p->items[4]).selection.layer, -1);
  EXPECT_EQ(op_name(p->items[0]), "CONTINUE");
  EXPECT_TRUE(is_task(p->items[0]));
  EXPECT_FALSE(is_task(p->items[1]));
  Diagnostics d2;
  auto again = parse_program(to_json(p->items), brick_scene(), d2);
  ASSERT_TRUE(again) << d2.joined();
  EXPECT_EQ(again->normalized, p->normalized);
}

TEST(PrimitivesV2, RefusesIncompleteV2Fields) {
  EXPECT_NE(problems(R"([{"op": "WALL", "target": "Table_2", "per_layer": 3}])")
                .find("a wall needs layers or height_m"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "STACK", "target": "Table_2"}])").find("a stack needs a count"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "LINEAR", "target": "Table_2", "count": 3, "spacing": "gap"}])")
                .find("spacing gap needs gap_m"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "CONTINUE", "structure": "brick_1", "add_layers": 1, "to_layers": 4}])")
                .find("at most one of"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "CONTINUE", "structure": "brick_99"}])")
                .find("\"brick_99\" is not an object"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "QUERY", "ask": "why"}])").find("is not one of"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "MOVE", "selection": {"by": "layer"}, "direction": "left", "magnitude_m": 0.1}])")
                .find("by layer needs 1"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "WALL", "target": "Table_2", "layers": 1, "per_layer": 2, "exclude": ["nope_1"]}])")
                .find("exclude[0]: \"nope_1\" is not an object"), std::string::npos);
}

TEST(Operations, OneRowPerPrimitiveInVariantOrder) {
  const auto& ops = operations();
  ASSERT_EQ(ops.size(), std::variant_size_v<Primitive>);
  for (const auto& o : ops) {
    EXPECT_TRUE(schema()["$defs"].contains(o.schema_def)) << o.name;
    EXPECT_EQ(find_operation(o.name), &o);
    EXPECT_FALSE(o.expander.empty()) << o.name;
  }
  EXPECT_EQ(op_name(Primitive{Wall{}}), "WALL");
  EXPECT_EQ(op_name(Primitive{Query{}}), "QUERY");
  EXPECT_EQ(find_operation("QUERY")->kind, OpKind::kQuery);
  EXPECT_EQ(find_operation("MOVE")->kind, OpKind::kRefinement);
  EXPECT_EQ(find_operation("NOPE"), nullptr);
}

TEST(Primitives, BuildModelRoundTripsAndNeedsAModel) {
  scene::Scene s = brick_scene();
  scene::TargetStructure t;
  scene::TargetElement e;
  e.id = "#1";
  e.ifc_type = "IfcBuildingElementPart";
  e.size = Vec3(0.215, 0.1025, 0.065);
  t.elements.push_back(e);
  s.set_target_structure(t);
  Diagnostics d;
  const json in = json::parse(R"([{"op": "BUILD_MODEL", "source": "Table_1", "target": "Table_2", "courses": 2,
                                   "shifts": [{"direction": "backward", "magnitude_m": 0.1}]}])");
  auto p = parse_program(in, s, d);
  ASSERT_TRUE(p) << d.joined();
  const auto& b = std::get<BuildModel>(p->items[0]);
  EXPECT_EQ(b.courses, 2);
  ASSERT_EQ(b.shifts.size(), 1u);
  EXPECT_EQ(b.shifts[0].direction, "backward");
  EXPECT_DOUBLE_EQ(b.shifts[0].magnitude, 0.1);
  EXPECT_EQ(op_name(p->items[0]), "BUILD_MODEL");
  EXPECT_TRUE(is_task(p->items[0]));
  // Its JSON, every default filled in, reads back as the same program.
  Diagnostics d2;
  auto again = parse_program(p->normalized, s, d2);
  ASSERT_TRUE(again) << d2.joined();
  EXPECT_EQ(again->normalized, p->normalized);
  EXPECT_EQ(p->normalized[0]["size_tolerance_m"], 0.005);
  // The schema bounds it; a scene without a model refuses it in words.
  EXPECT_NE(problems(R"([{"op": "BUILD_MODEL", "target": "Table_2", "courses": 0}])").find("courses"), std::string::npos);
  EXPECT_NE(problems(R"([{"op": "BUILD_MODEL", "target": "Table_2"}])").find("the scene has no building model to build"),
            std::string::npos);
}

TEST(Primitives, AmountsAreBounded) {
  EXPECT_EQ(amount_to_metres("tiny"), 0.01);
  EXPECT_EQ(amount_to_metres("a_lot"), 0.20);
  EXPECT_FALSE(amount_to_metres("huge"));
}

}  // namespace
}  // namespace mortar::primitives

// Issue 14: ARC and STEPPED parse with their defaults, their normalized JSON parses back to the
// same program, and what the schema cannot say is refused in words.
namespace mortar::primitives {
namespace {

TEST(CurvesAndSteps, ArcAndSteppedRoundTrip) {
  Diagnostics d;
  const json in = json::parse(R"([{"op":"ARC","target":"Table_2","count":12,"angle_deg":90},
    {"op":"ARC","target":"Table_2","count":8,"radius_m":1.0,"form":"row","gap_m":0.01,"opens":"left"},
    {"op":"STEPPED","shape":"pyramid","target":"Table_2","base":3},
    {"op":"STEPPED","shape":"stairs","target":"Table_2","steps":3,"reverse":true},
    {"op":"STEPPED","shape":"racked_end","target":"Table_2","base":3,"layers":3}])");
  auto p = parse_program(in, brick_scene(), d);
  ASSERT_TRUE(p) << d.joined();
  const auto& arc = std::get<Arc>(p->items[0]);
  EXPECT_EQ(arc.count, 12);
  EXPECT_TRUE(arc.wall);
  EXPECT_EQ(arc.layers, 1);
  EXPECT_EQ(arc.opens, "backward");
  EXPECT_FALSE(arc.radius_m.has_value());
  EXPECT_DOUBLE_EQ(*arc.angle_deg, 90.0);
  const auto& row = std::get<Arc>(p->items[1]);
  EXPECT_FALSE(row.wall);
  EXPECT_DOUBLE_EQ(row.gap, 0.01);
  EXPECT_EQ(std::get<Stepped>(p->items[3]).shape, StepShape::kStairs);
  EXPECT_TRUE(std::get<Stepped>(p->items[3]).reverse);
  EXPECT_EQ(op_name(p->items[0]), "ARC");
  EXPECT_EQ(op_name(p->items[2]), "STEPPED");
  EXPECT_TRUE(is_task(p->items[4]));
  Diagnostics d2;
  auto back = parse_program(p->normalized, brick_scene(), d2);
  ASSERT_TRUE(back) << d2.joined();
  EXPECT_EQ(back->normalized, p->normalized);
}

TEST(CurvesAndSteps, RefusedInWords) {
  EXPECT_NE(problems(R"([{"op":"ARC","target":"Table_2","count":12}])")
                .find("an ARC needs two of count, radius_m and angle_deg"), std::string::npos);
  EXPECT_NE(problems(R"([{"op":"ARC","target":"Table_2","count":12,"angle_deg":90,"joint_gap_m":0.02}])")
                .find("joint_gap_m"), std::string::npos);
  EXPECT_NE(problems(R"([{"op":"ARC","target":"Table_2","count":12,"angle_deg":90,"form":"row","joint_gap_m":0.01}])")
                .find("goes with form wall"), std::string::npos);
  EXPECT_NE(problems(R"([{"op":"STEPPED","shape":"stairs","target":"Table_2"}])")
                .find("primitives[0].steps: is missing"), std::string::npos);
  EXPECT_NE(problems(R"([{"op":"STEPPED","shape":"racked_end","target":"Table_2","base":3}])")
                .find("racked_end wall needs its courses"), std::string::npos);
  EXPECT_NE(problems(R"([{"op":"ARC","target":"Table_2","count":12,"radius_m":1,"x":0.4}])").find("x"),
            std::string::npos);
}

}  // namespace
}  // namespace mortar::primitives
