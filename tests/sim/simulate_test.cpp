// Verifies the MuJoCo physics check: the paper's wall and timber scenes stand as planned; a wall
// overhanging a narrow table (the planner's own overhang check bypassed) and a tower of dowels
// stood on end fall, and the sentence names them; the model loads and carries the scene's masses.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../execute/exec_fixture.hpp"
#include "mortar/sim/simulate.hpp"

namespace mortar::sim {
namespace {

namespace et = mortar::execute::testing;

struct Simulated {
  Result result;
  double planned = 0.0;  // [s] the trajectory's duration
};

// Plans `program` and runs the physics check; a step that fails stops the test (ASSERT), so
// nothing below reads a result that is not there. Call through ASSERT_NO_FATAL_FAILURE.
void run(const scene::Scene& s, const std::string& program, Simulated* out, bool check_layout = true) {
  auto layout = et::apply(program, s, check_layout);
  ASSERT_TRUE(layout) << layout.error().message();
  auto p = et::plan_all(*layout, s);
  ASSERT_TRUE(p) << p.error().message();
  auto r = simulate(s, *layout, p->trajectory);
  ASSERT_TRUE(r) << r.error().message();
  out->result = std::move(*r);
  out->planned = p->trajectory.duration();
}

TEST(Simulate, PaperWallStandsAsPlanned) {
  Simulated sim;
  ASSERT_NO_FATAL_FAILURE(run(et::load_example("brick_wall.json"), et::kPaperWall, &sim));
  const Result& r = sim.result;
  EXPECT_TRUE(r.ok) << r.message;
  ASSERT_EQ(r.objects.size(), 9u);
  for (const auto& o : r.objects) {
    EXPECT_LE(o.position_error, 0.002) << o.name;
    EXPECT_LE(o.angle_error, deg_to_rad(1.0)) << o.name;
    EXPECT_DOUBLE_EQ(o.mass, 2.3) << o.name;  // the scene's mass
  }
  // The whole trajectory was simulated, then the settling, the four pushes and the settling again.
  const Settings st;
  EXPECT_NEAR(r.simulated, sim.planned + 2 * st.settle + 4 * st.shake, 2 * st.timestep)
      << "planned " << sim.planned << " s of motion";
  EXPECT_EQ(r.warnings, 0) << "MuJoCo counted numerical warnings";
  EXPECT_NEAR(r.real_time_factor * r.wall, r.simulated, 1e-9 * r.simulated) << "the factor is simulated / wall time";
  EXPECT_NE(r.message.find("all 9 placed objects came to rest"), std::string::npos) << r.message;
}

TEST(Simulate, PaperBeamsStandAsPlanned) {
  Simulated sim;
  ASSERT_NO_FATAL_FAILURE(run(et::load_example("timber_beams.json"), et::kPaperBeams, &sim));
  const Result& r = sim.result;
  EXPECT_TRUE(r.ok) << r.message;
  EXPECT_EQ(r.objects.size(), 5u);
  const auto j = result_to_json(r);
  EXPECT_EQ(j["ok"], true);
  ASSERT_EQ(j["objects"].size(), 5u);
  EXPECT_EQ(j["objects"][0]["verdict"], "stands");
}

TEST(Simulate, WallOverhangingTheTableEdgeFalls) {
  // The planner would refuse this wall; build it anyway to see physics refuse it too.
  const auto s = et::load_data("sim_overhang_narrow_table.json");
  ASSERT_FALSE(et::apply(et::kPaperWall, s)) << "the planner's overhang check should refuse it";
  // fit: false lays it exactly as asked, where the planner would otherwise refuse it outright.
  const std::string as_asked = R"([{"op": "WALL", "source": "Table_1", "target": "Table_2", "object_type": "brick",
                                    "layers": 3, "per_layer": 3, "fit": false}])";
  Simulated sim;
  ASSERT_NO_FATAL_FAILURE(run(s, as_asked, &sim, /*check_layout=*/false));
  const Result& r = sim.result;
  EXPECT_FALSE(r.ok);
  // The end columns fall; the middle column stands.
  for (const char* name : {"brick_1", "brick_3", "brick_4", "brick_6", "brick_7", "brick_9"}) {
    EXPECT_NE(r.message.find(std::string(name) + " fell"), std::string::npos) << r.message;
  }
  for (const char* name : {"brick_2", "brick_5", "brick_8"}) {
    EXPECT_EQ(r.message.find(name), std::string::npos) << r.message;
  }
  EXPECT_NE(r.message.find("3 of 9 stand as planned"), std::string::npos) << r.message;
}

TEST(Simulate, TowerTooSlenderToStandFalls) {
  const auto s = et::load_data("sim_slender_tower.json");
  Simulated sim;
  ASSERT_NO_FATAL_FAILURE(run(s, R"([{"op": "STACK", "source": "Table_1", "target": "Table_2", "count": 3}])", &sim));
  const Result& r = sim.result;
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("dowel_"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("fell"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("none of the placed objects stands as planned"), std::string::npos) << r.message;
}

TEST(Simulate, OneDowelStandsOnItsOwn) {
  const auto s = et::load_data("sim_slender_tower.json");
  Simulated sim;
  ASSERT_NO_FATAL_FAILURE(run(s, R"([{"op": "STACK", "source": "Table_1", "target": "Table_2", "count": 1}])", &sim));
  EXPECT_TRUE(sim.result.ok) << sim.result.message;
}

TEST(Simulate, ModelHasStaticSupportsAndFreeObjects) {
  const auto s = et::load_example("brick_wall.json");
  auto layout = et::apply(et::kPaperWall, s);
  ASSERT_TRUE(layout) << layout.error().message();
  const std::string xml = model_xml(s, *layout);
  EXPECT_NE(xml.find("<geom name=\"Table_1\" type=\"box\""), std::string::npos);
  EXPECT_NE(xml.find("<body name=\"brick_1\""), std::string::npos);
  EXPECT_NE(xml.find("<freejoint/>"), std::string::npos);
  EXPECT_NE(xml.find("mocap=\"true\""), std::string::npos);
  EXPECT_NE(xml.find("robot_forearm"), std::string::npos);
}

TEST(Simulate, MassFromMaterialOrDefault) {
  scene::Object o;
  o.size = Vec3(0.1, 0.1, 0.1);
  o.material = "timber";
  EXPECT_NEAR(object_mass(o), 0.5, 1e-12);
  o.material = "unobtainium";
  o.type = "widget";
  EXPECT_NEAR(object_mass(o), 1.0, 1e-12);
  o.mass = 3.0;
  EXPECT_DOUBLE_EQ(object_mass(o), 3.0);
}

}  // namespace
}  // namespace mortar::sim
