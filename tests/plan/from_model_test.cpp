// BUILD_MODEL (plan/from_model.cpp) against a target structure made by hand, in the paper's
// brick-wall and timber-beam scenes: every element by an object of matching type and size,
// bottom course first, the model's spacing kept, centred on the target, courses and shifts as
// said, and refusals that name the element or the count.
#include <gtest/gtest.h>

#include "plan_fixture.hpp"

namespace mortar::plan {
namespace {

using testing::apply;
using testing::load;

// `courses` × `per` bricks 215 × 102.5 × 65 mm with `joint` head joints, at a model origin far
// from the scene's (the planner only keeps their spacing), the first `turned` a quarter turn.
scene::TargetStructure brick_model(int courses, int per, double joint = 0.0) {
  scene::TargetStructure t;
  t.source = "wall.ifc";
  t.length_unit = "MILLIMETRE";
  t.metres_per_unit = 0.001;
  for (int k = 0; k < courses; ++k) {
    for (int i = 0; i < per; ++i) {
      scene::TargetElement e;
      e.id = "#" + std::to_string(100 + k * per + i);
      e.ifc_type = "IfcBuildingElementPart";
      e.name = "brick";
      e.size = Vec3(0.215, 0.1025, 0.065);
      e.X_MO = make_pose(Vec3(12.0 + i * (0.215 + joint), 40.0, 3.0 + 0.0325 + k * 0.065));
      t.elements.push_back(e);
    }
  }
  t.unmapped.push_back({"#900", "IfcDoor", "mortar builds walls and their parts, members, beams and building element proxies"});
  return t;
}

scene::Scene with_model(const char* scene_name, scene::TargetStructure t) {
  scene::Scene s = load(scene_name);
  s.set_target_structure(std::move(t));
  return s;
}

TEST(BuildModel, NineBricksInThreeCoursesCentredOnTable2) {
  const auto s = with_model("brick_wall.json", brick_model(3, 3));
  auto l = apply({}, R"([{"op": "BUILD_MODEL", "source": "Table_1", "target": "Table_2"}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 9u);
  const scene::Object& table = *s.find("Table_2");
  const double top = table.box().top_z();
  double cx = 0, cy = 0;
  for (std::size_t i = 0; i < 9; ++i) {
    const auto& p = l->placements[i];
    EXPECT_EQ(s.find(p.object)->type, "brick");
    EXPECT_NEAR(p.X_W_to.translation().z(), top + 0.0325 + static_cast<double>(i / 3) * 0.065, 1e-9) << p.object;
    cx += p.X_W_to.translation().x() / 9;
    cy += p.X_W_to.translation().y() / 9;
  }
  // The model's spacing is kept (bricks end to end), its footprint centred on the table.
  EXPECT_NEAR(l->placements[1].X_W_to.translation().x() - l->placements[0].X_W_to.translation().x(), 0.215, 1e-9);
  EXPECT_NEAR(cx, table.X_WO.translation().x(), 1e-9);
  EXPECT_NEAR(cy, table.X_WO.translation().y(), 1e-9);
  ASSERT_EQ(l->tasks.size(), 1u);
  EXPECT_EQ(l->tasks[0].op, "BUILD_MODEL");
}

TEST(BuildModel, TheMessageNamesWhatWasNotMapped) {
  const auto s = with_model("brick_wall.json", brick_model(1, 3));
  Diagnostics d;
  auto prog = primitives::parse_program(nlohmann::json::parse(R"([{"op": "BUILD_MODEL", "target": "Table_2"}])"), s, d);
  ASSERT_TRUE(prog) << d.joined();
  auto a = apply_primitive({}, prog->items[0], s);
  ASSERT_TRUE(a) << a.error().message();
  EXPECT_NE(a->message.find("; #900 IfcDoor not built: the model reader could not map it)"), std::string::npos)
      << a->message;
  EXPECT_NE(a->message.find("3 of 3 elements of wall.ifc"), std::string::npos) << a->message;
}

TEST(BuildModel, OnlyTheFirstCoursesAndShiftsAsSaid) {
  const auto s = with_model("brick_wall.json", brick_model(3, 3));
  auto all = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2"}])", s);
  auto two = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2", "courses": 2,
                           "shifts": [{"direction": "backward", "magnitude_m": 0.1}, {"direction": "left", "magnitude_m": 0.05}]}])",
                   s);
  ASSERT_TRUE(all) << all.error().message();
  ASSERT_TRUE(two) << two.error().message();
  ASSERT_EQ(two->placements.size(), 6u);
  // Two courses are the same footprint: the same places, 10 cm toward the front edge (−y) and
  // 5 cm to the left (−x) of Table_2.
  for (std::size_t i = 0; i < 6; ++i) {
    const Vec3 d = two->placements[i].X_W_to.translation() - all->placements[i].X_W_to.translation();
    EXPECT_NEAR(d.x(), -0.05, 1e-9);
    EXPECT_NEAR(d.y(), -0.10, 1e-9);
    EXPECT_NEAR(d.z(), 0.0, 1e-9);
  }
}

TEST(BuildModel, RefusalsNameTheCountTheElementAndTheTable) {
  const auto s = with_model("brick_wall.json", brick_model(3, 3));
  auto more = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2", "courses": 4}])", s);
  ASSERT_FALSE(more);
  EXPECT_NE(more.error().message().find("has only 3 courses, not 4"), std::string::npos) << more.error().message();
  // Ten bricks a course: the tenth brick has no object left.
  const auto big = with_model("brick_wall.json", brick_model(1, 10, 0.0));
  auto none = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2"}])", big);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message().find("#109 (IfcBuildingElementPart \"brick\", 215 × 102.5 × 65 mm)"), std::string::npos)
      << none.error().message();
  EXPECT_NE(none.error().message().find("all used"), std::string::npos) << none.error().message();
  // Too far back for the table.
  auto off = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2", "shifts": [{"direction": "forward", "magnitude_m": 1.0}]}])", s);
  ASSERT_FALSE(off);
  EXPECT_NE(off.error().message().find("does not fit on Table_2 where the shift puts it"), std::string::npos)
      << off.error().message();
}

TEST(BuildModel, ElementsOfAnotherSizeMatchNothing) {
  auto t = brick_model(1, 1);
  t.elements[0].size = Vec3(0.24, 0.115, 0.071);  // a German NF brick: not the supply's
  const auto s = with_model("brick_wall.json", t);
  auto l = apply({}, R"([{"op": "BUILD_MODEL", "target": "Table_2"}])", s);
  ASSERT_FALSE(l);
  EXPECT_NE(l.error().message().find("none is of a matching type within 5 mm of its size"), std::string::npos)
      << l.error().message();
}

TEST(BuildModel, BeamsAcrossTheModelAreTurnedToMatch) {
  // Five studs 0.9 m long running along the model's y: the scene's beams lie along x, so each is
  // turned a quarter.
  scene::TargetStructure t;
  for (int i = 0; i < 5; ++i) {
    scene::TargetElement e;
    e.id = "#" + std::to_string(10 + i);
    e.ifc_type = "IfcBeam";
    e.size = Vec3(0.089, 0.9, 0.038);
    e.X_MO = make_pose(Vec3(i * 0.15, 0.0, 0.019));
    t.elements.push_back(e);
  }
  const auto s = with_model("timber_beams.json", t);
  auto l = apply({}, R"([{"op": "BUILD_MODEL", "source": "Stack_1", "target": "Assembly_Table"}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 5u);
  for (const auto& p : l->placements) {
    EXPECT_NEAR(std::abs(p.X_W_to.linear()(1, 0)), 1.0, 1e-9) << p.object << " should lie along the table's y";
  }
  EXPECT_NEAR(l->placements[1].X_W_to.translation().x() - l->placements[0].X_W_to.translation().x(), 0.15, 1e-9);
}

TEST(BuildModel, WithoutABuildingModelTheProgramIsRefused) {
  const auto s = load("brick_wall.json");
  Diagnostics d;
  EXPECT_FALSE(primitives::parse_program(nlohmann::json::parse(R"([{"op": "BUILD_MODEL", "target": "Table_2"}])"), s, d));
  EXPECT_NE(d.joined().find("the scene has no building model to build"), std::string::npos) << d.joined();
}

}  // namespace
}  // namespace mortar::plan
