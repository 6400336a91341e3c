// Verifies studio/views.hpp, what the page reads, against the session it shows: a turn's view
// keeps the conversation's fields and drops the plan's (a question keeps its choices, a refusal
// its subject); the plan view carries the contract's placements and motions and a compact
// trajectory whose every segment ends at the plan's own configuration; the robot view is the
// scene's arm (its base, home and axes as the description states them); the session view
// follows approval and undo; an object that names a mesh is drawn from its triangles.
#include "mortar/studio/views.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <unistd.h>

#include <filesystem>
#include <set>
#include <vector>

#include "mortar/robot/geometry.hpp"
#include "mortar/robot/registry.hpp"
#include "../support/meshes.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

using nlohmann::json;

const char* kPaper = "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";

// The paper's wall, planned once for the whole file (planning is the costly part).
const session::Session& paper_wall() {
  static const session::Session s = [] {
    session::Session out(mortar::testing::load_example("brick_wall.json"));
    EXPECT_EQ(out.say(kPaper).status, session::Status::kOk);
    return out;
  }();
  return s;
}

TEST(Views, ATurnKeepsTheConversationAndNotThePlan) {
  const session::Session& s = paper_wall();
  const json t = turn_view(s.turns().front(), s.scene());
  EXPECT_EQ(t["turn"], 1);
  EXPECT_EQ(t["said"], kPaper);
  EXPECT_EQ(t["status"], "ok");
  EXPECT_NE(t["message"].get<std::string>().find("9 bricks"), std::string::npos) << t["message"];
  EXPECT_FALSE(t["primitives"].empty());
  for (const char* dropped : {"placements", "motions", "robot"}) EXPECT_FALSE(t.contains(dropped)) << dropped;
}

TEST(Views, AQuestionKeepsItsChoicesAndARefusalItsSubject) {
  session::Session three(mortar::testing::load_data("studio_three_tables.json"));
  const json q = turn_view(three.say("put the bricks on the table"), three.scene());
  EXPECT_EQ(q["status"], "needs_clarification") << q.dump();
  ASSERT_TRUE(q.contains("choices")) << q.dump();
  EXPECT_GE(q["choices"].size(), 2u);

  session::Session s = paper_wall();
  const json r = turn_view(s.say("move the wall 2 m to the left"), s.scene());
  EXPECT_EQ(r["status"], "infeasible") << r.dump();
  ASSERT_TRUE(r.contains("subject")) << r.dump();
  EXPECT_NE(r["message"].get<std::string>().find(r["subject"].get<std::string>()), std::string::npos) << r.dump();
}

TEST(Views, AnEmptySessionHasAnEmptyPlanAndNoTrajectory) {
  const session::Session s(mortar::testing::load_example("brick_wall.json"));
  const json p = plan_view(s);
  EXPECT_TRUE(p["placements"].empty());
  EXPECT_TRUE(p["motions"].empty());
  EXPECT_FALSE(p.contains("trajectory"));
  EXPECT_EQ(p["robot"]["model"], "kuka_kr60_3");
}

TEST(Views, ThePlansTrajectoryEndsEachSegmentWhereThePlanIs) {
  const session::Session& s = paper_wall();
  const json p = plan_view(s);
  ASSERT_EQ(p["placements"].size(), 9u);
  ASSERT_EQ(p["motions"].size(), 54u);
  ASSERT_TRUE(p.contains("trajectory"));
  const json& t = p["trajectory"];
  EXPECT_EQ(t["form"], "segments");
  const auto& traj = s.plan().trajectory;
  EXPECT_NEAR(t["duration_s"].get<double>(), traj.duration(), 1e-6);
  ASSERT_EQ(t["segments"].size(), traj.segments.size());
  for (std::size_t k = 0; k < traj.segments.size(); ++k) {
    const json& seg = t["segments"][k];
    const auto& times = seg["t"];
    ASSERT_FALSE(times.empty()) << "segment " << k;
    EXPECT_EQ(seg["q_deg"].size(), 6 * times.size()) << "segment " << k;
    EXPECT_EQ(seg["qd_deg_s"].size(), 6 * times.size()) << "segment " << k;
    for (std::size_t i = 1; i < times.size(); ++i) EXPECT_GE(times[i].get<double>(), times[i - 1].get<double>()) << "segment " << k;
    const robot::Joints& end = traj.segments[k].path.back();
    const std::size_t last = 6 * (times.size() - 1);
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(seg["q_deg"][last + j].get<double>(), rad_to_deg(end[j]), 1e-3) << "segment " << k << " joint " << j + 1;
    }
  }
  EXPECT_EQ(plan_view(s), p) << "the same plan gives the same view";
}

// The jaws' opening of each segment, carried forward from where the view gives it.
std::vector<double> jaw_openings(const json& segments) {
  std::vector<double> out;
  double jaw = -1.0;
  for (const json& seg : segments) {
    if (seg.contains("jaw_opening_m")) {
      EXPECT_NE(seg["jaw_opening_m"].get<double>(), jaw) << "given again where it did not change";
      jaw = seg["jaw_opening_m"].get<double>();
    }
    out.push_back(jaw);
  }
  return out;
}

TEST(Views, TheTrajectoryGivesTheJawsTheOpeningItsChecksTested) {
  // The paper's bricks are wider than the jaws open: fully open throughout, given once.
  const robot::GripperDescription gd;
  const json wall = plan_view(paper_wall())["trajectory"]["segments"];
  ASSERT_FALSE(wall.empty());
  EXPECT_TRUE(wall[0].contains("jaw_opening_m"));
  for (double jaw : jaw_openings(wall)) EXPECT_NEAR(jaw, gd.max_opening, 1e-9);
  // A 5 cm block: the jaws close on it (25 mm from the axis) and open 10 mm wider.
  session::Session s(mortar::testing::load_data("scenes_gen9c/only_table.json"));
  ASSERT_EQ(s.apply(json::parse(R"([{"op":"STACK","target":"Work_Table","objects":["purple_block","black_block"]}])"),
                    "put the black block on the purple one", "test")
                .status,
            session::Status::kOk);
  const json segs = plan_view(s)["trajectory"]["segments"];
  const auto& traj = s.plan().trajectory;
  ASSERT_EQ(segs.size(), traj.segments.size());
  std::set<double> seen;
  const std::vector<double> jaws = jaw_openings(segs);
  for (std::size_t k = 0; k < segs.size(); ++k) {
    EXPECT_NEAR(jaws[k], traj.segments[k].jaw_opening, 1e-5) << "segment " << k;
    seen.insert(std::round(jaws[k] * 1e4) / 1e4);
  }
  EXPECT_EQ(seen, (std::set<double>{0.025, 0.035})) << "closed on the block, and open by the clearance";
}

TEST(Views, TheRobotIsTheScenesArm) {
  const scene::Scene sc = mortar::testing::load_example("brick_wall_ur10e.json");
  const json r = robot_view(sc);
  const auto& model = robot::robot_model("ur10e");
  EXPECT_EQ(r["model"], "ur10e");
  EXPECT_EQ(r["title"], model.description().title);
  EXPECT_EQ(r["base"], pose_to_json(sc.robot().X_WB));
  ASSERT_EQ(r["home_deg"].size(), 6u);
  ASSERT_EQ(r["axes"].size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(r["home_deg"][i].get<double>(), rad_to_deg(model.home()[i]), 1e-9);
    EXPECT_EQ(r["axes"][i]["name"], model.description().joints[i].name);
    EXPECT_NEAR(r["axes"][i]["max_deg"].get<double>(), rad_to_deg(model.limits()[i].max), 1e-9);
  }
  EXPECT_EQ(r["frames"].size(), 8u);
  EXPECT_FALSE(r["solids"].empty());
}

TEST(Views, TheSessionFollowsApprovalAndUndo) {
  session::Session s = paper_wall();
  json v = session_view(s);
  EXPECT_EQ(v["turns"].size(), 1u);
  EXPECT_EQ(v["approved"], false);
  EXPECT_EQ(v["undo_depth"], 1);
  EXPECT_EQ(v["scene"]["name"], s.scene().name());
  EXPECT_EQ(v["plan"], plan_view(s));
  ASSERT_TRUE(s.approve());
  EXPECT_EQ(session_view(s)["approved"], true);
  s.say("undo");
  v = session_view(s);
  EXPECT_EQ(v["turns"].size(), 2u);
  EXPECT_EQ(v["undo_depth"], 0);
  EXPECT_EQ(v["approved"], false) << "an empty plan is not approved";
  EXPECT_TRUE(v["plan"]["placements"].empty());
}

TEST(Views, TheMeshesAreTheSceneObjectsTriangles) {
  EXPECT_EQ(meshes_view(paper_wall().scene()), json::object()) << "boxes only";
  // The paper's scene with brick_9 drawn as an L the test writes (0.215 × 0.1025 × 0.065 m).
  namespace fs = std::filesystem;
  const fs::path file = fs::temp_directory_path() / ("mortar_views_l_" + std::to_string(::getpid()) + ".ply");
  mortar::testing::write_ply(file, mortar::testing::triangles_of({{{0, 0, 0}, {0.215, 0.05, 0.065}}, {{0, 0.05, 0}, {0.05, 0.1025, 0.065}}}));
  json j = scene::scene_to_json(mortar::testing::load_example("brick_wall.json"));
  for (json& o : j["objects"]) {
    if (o["name"] == "brick_9") o["mesh"] = file.string();
  }
  Diagnostics d;
  const auto sc = scene::parse_scene(j, d);
  fs::remove(file);
  ASSERT_TRUE(sc) << d.joined();
  const json m = meshes_view(*sc);
  ASSERT_EQ(m.size(), 1u) << m.dump();
  ASSERT_TRUE(m.contains("brick_9"));
  const auto& mesh = *sc->find("brick_9")->mesh;
  EXPECT_EQ(m["brick_9"]["vertices"].size(), 3 * mesh.vertices.size());
  EXPECT_EQ(m["brick_9"]["triangles"].size(), 3 * mesh.triangles.size());
  EXPECT_EQ(mesh.triangles.size(), 24u);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(m["brick_9"]["vertices"][3 * i + k].get<double>(), mesh.vertices[i][static_cast<Eigen::Index>(k)], 1e-6);
  }
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(m["brick_9"]["triangles"][3 * t + k], mesh.triangles[t][k]);
  }
}

}  // namespace
}  // namespace mortar::studio
