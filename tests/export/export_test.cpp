// The exports of the paper's two scenarios against golden files (KRL .src/.dat, JSON, CSV), the
// KRL read back point by point against the plan (each keyframe at the point a table below states) (A/B/C → rotation, S/T → configuration, FK of
// the E6AXIS points; 0.01 mm and 0.001°), the approval gate, the preflight's plain-word findings
// and the plan checksum.
//
// Regenerate the golden files after an intended change of the output with
//   MORTAR_UPDATE_GOLDEN=1 ctest -R export
// (or run export_test with that variable set), then review the diff in tests/data/golden/export.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "export_fixture.hpp"
#include "mortar/export/export.hpp"
#include "mortar/robot/registry.hpp"
#include "mortar/export/krl.hpp"
#include "mortar/plan/motion.hpp"
#include "../support/scenes.hpp"

namespace mortar::robot_program {
namespace {

using testing::kBeams;
using testing::kWall;
using testing::make_session;
using testing::Scenario;
using testing::check_golden;
using testing::read_text;
using testing::update_golden;
using testing::kGoldenDir;

TEST(GoldenTest, WallKrl) { check_golden(kWall, Format::kKrl); }
TEST(GoldenTest, WallJson) { check_golden(kWall, Format::kJson); }
TEST(GoldenTest, WallCsv) { check_golden(kWall, Format::kCsv); }
TEST(GoldenTest, BeamsKrl) { check_golden(kBeams, Format::kKrl); }
TEST(GoldenTest, BeamsJson) { check_golden(kBeams, Format::kJson); }
TEST(GoldenTest, BeamsCsv) { check_golden(kBeams, Format::kCsv); }

// ---- KRL read back

// The known plans, stated as data rather than derived by the exporter's own rule. Each
// placement of the wall (9) and of the beams (5) is these eight trajectory segments, then one
// segment goes home:
const char* const kCycle[] = {"approach", "descend", "grasp", "lift", "transfer", "place", "release", "retreat"};
// and the KRL point each keyframe (the plan's six steps per placement) stands at — XPn is the
// end of segment n: approach, descend, grasp and lift at their own segment, the transfer at the
// end of the final descent ("place", not the "transfer" segment above it), release at its own.
const std::vector<std::string> kWallKeyframePoints = {
    "XP1",  "XP2",  "XP3",  "XP4",  "XP6",  "XP7",  "XP9",  "XP10", "XP11", "XP12", "XP14", "XP15", "XP17", "XP18",
    "XP19", "XP20", "XP22", "XP23", "XP25", "XP26", "XP27", "XP28", "XP30", "XP31", "XP33", "XP34", "XP35", "XP36",
    "XP38", "XP39", "XP41", "XP42", "XP43", "XP44", "XP46", "XP47", "XP49", "XP50", "XP51", "XP52", "XP54", "XP55",
    "XP57", "XP58", "XP59", "XP60", "XP62", "XP63", "XP65", "XP66", "XP67", "XP68", "XP70", "XP71"};
const std::vector<std::string> kBeamsKeyframePoints = {
    "XP1",  "XP2",  "XP3",  "XP4",  "XP6",  "XP7",  "XP9",  "XP10", "XP11", "XP12", "XP14", "XP15", "XP17", "XP18", "XP19",
    "XP20", "XP22", "XP23", "XP25", "XP26", "XP27", "XP28", "XP30", "XP31", "XP33", "XP34", "XP35", "XP36", "XP38", "XP39"};

const std::vector<std::string>& keyframe_points(const Scenario& sc) {
  return std::string(sc.name) == "brick_wall" ? kWallKeyframePoints : kBeamsKeyframePoints;
}

void check_parse_back(const Scenario& sc) {
  const session::Session s = make_session(sc);
  auto p = generate(s, Format::kKrl, Settings{}, Provenance{sc.scene_file, ""});
  ASSERT_TRUE(p) << p.error().message();
  ASSERT_EQ(p->files.size(), 2u);
  auto krl = read_krl(p->files[0].text, p->files[1].text);
  ASSERT_TRUE(krl) << krl.error().message();
  const auto& plan = s.plan();
  const auto& model = robot::robot_model("kuka_kr60_3");
  const robot::Arm arm = plan::make_arm(s.scene());
  EXPECT_EQ(krl->name, sc.name);
  EXPECT_EQ(krl->checksum, plan_checksum(s));
  ASSERT_TRUE(krl->base && krl->tool);
  const Pose X_B_base = krl_to_pose(*krl->base);   // $BASE in $WORLD (= the robot base)
  const Pose X_flange_T = krl_to_pose(*krl->tool);  // $TOOL in $FLANGE
  // The plan is the known one: its segments are the cycle above per placement, then home.
  const auto& segments = plan.trajectory.segments;
  const std::vector<std::string>& points = keyframe_points(sc);
  ASSERT_EQ(plan.motions.size(), points.size());
  ASSERT_EQ(segments.size(), plan.layout.placements.size() * std::size(kCycle) + 1);
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) {
    ASSERT_EQ(execute::to_string(segments[k].kind), kCycle[k % std::size(kCycle)]) << "segment " << k;
  }
  ASSERT_EQ(segments.back().kind, execute::SegmentKind::kHome);
  // Home first, then one move per trajectory segment, the last of which goes home (an E6AXIS).
  ASSERT_EQ(krl->moves.size(), segments.size() + 1);
  for (const KrlMove* home : {&krl->moves.front(), &krl->moves.back()}) {
    const KrlPoint* pt = krl->find(home->point);
    ASSERT_TRUE(pt && pt->axis);
    EXPECT_EQ(home->kind, "PTP");
    const Pose X_home = arm.tcp_pose(pt->joints);
    EXPECT_LT(position_error(X_home, arm.tcp_pose(robot::robot_model("kuka_kr60_3").home())), 1e-5);
    for (int i = 0; i < robot::kAxes; ++i) EXPECT_NEAR(pt->joints[static_cast<std::size_t>(i)], robot::robot_model("kuka_kr60_3").home()[static_cast<std::size_t>(i)], 1e-9);
  }
  // The exporter says which point each keyframe stands at (the JSON program's keyframes, the
  // .dat's "keyframe N" comments): the points of the table.
  auto json_program = generate(s, Format::kJson, Settings{}, Provenance{sc.scene_file, ""});
  ASSERT_TRUE(json_program) << json_program.error().message();
  const nlohmann::json keyframes = nlohmann::json::parse(json_program->files[0].text)["keyframes"];
  ASSERT_EQ(keyframes.size(), points.size());
  const Pose X_BW = s.scene().robot().X_WB.inverse(Eigen::Isometry);
  for (std::size_t i = 0; i < plan.motions.size(); ++i) {
    const plan::Motion& m = plan.motions[i];
    const std::string step = plan::to_string(m.step);
    EXPECT_EQ(keyframes[i]["point"], points[i]) << "keyframe " << i + 1 << " (" << m.object << " " << step << ")";
    EXPECT_NE(p->files[1].text.find("(keyframe " + std::to_string(i + 1) + ": " + step + ")"), std::string::npos)
        << "the .dat does not mark keyframe " << i + 1;
    const std::size_t j = std::stoul(points[i].substr(2)) - 1;  // XPn: the end of segment n
    const KrlMove& mv = krl->moves[j + 1];
    ASSERT_EQ(mv.point, points[i]) << "keyframe " << i + 1;
    EXPECT_EQ(segments[j].object, m.object) << mv.point;
    const KrlPoint* pt = krl->find(mv.point);
    ASSERT_TRUE(pt != nullptr && !pt->axis) << mv.point;
    EXPECT_EQ(mv.kind, segments[j].cartesian || segments[j].path.size() == 1 ? "LIN" : "PTP") << mv.point;
    EXPECT_EQ(mv.blended, segments[j].blend > 0.0) << mv.point << ": blended exactly where the trajectory blends";
    // A/B/C → rotation: the TCP pose, in the robot base frame.
    const Pose X_BT = X_B_base * krl_to_pose(pt->frame);
    const Pose X_BT_plan = X_BW * m.X_W_tcp;
    EXPECT_LT(position_error(X_BT, X_BT_plan), 1e-5) << mv.point << " (0.01 mm)";
    EXPECT_LT(rotation_error(X_BT, X_BT_plan), deg_to_rad(0.001)) << mv.point << " (0.001°)";
    // S/T → the configuration: the plan's joints, and their FK is the plan's pose.
    const Pose X_B_tool0 = X_BT * X_flange_T.inverse() * X_flange_tool0();
    const auto q = joints_for(model, X_B_tool0, pt->status, pt->turn);
    ASSERT_TRUE(q.has_value()) << mv.point << " S " << pt->status << " T " << pt->turn;
    for (int a = 0; a < robot::kAxes; ++a) {
      EXPECT_NEAR((*q)[static_cast<std::size_t>(a)], m.joints[static_cast<std::size_t>(a)], deg_to_rad(0.001))
          << mv.point << " A" << a + 1;
    }
    const Pose X_fk = arm.tcp_pose(*q);
    EXPECT_LT(position_error(X_fk, m.X_W_tcp), 1e-5) << mv.point;
    EXPECT_LT(rotation_error(X_fk, m.X_W_tcp), deg_to_rad(0.001)) << mv.point;
  }
}

TEST(ParseBackTest, WallPointsMatchThePlan) { check_parse_back(kWall); }
TEST(ParseBackTest, BeamsPointsMatchThePlan) { check_parse_back(kBeams); }

// The KRL's point sequence is the trajectory's: move k+1 goes to the end configuration of segment
// k (PTP for a joint-space segment, LIN for a straight line or a dwell), the last one home.
void check_follows_trajectory(const Scenario& sc) {
  const session::Session s = make_session(sc);
  auto p = generate(s, Format::kKrl, Settings{}, Provenance{sc.scene_file, ""});
  ASSERT_TRUE(p) << p.error().message();
  auto krl = read_krl(p->files[0].text, p->files[1].text);
  ASSERT_TRUE(krl) << krl.error().message();
  EXPECT_EQ(p->files[0].text.find("keyframes: the timed trajectory"), std::string::npos) << "no keyframe warning";
  const auto& segments = s.plan().trajectory.segments;
  const auto& model = robot::robot_model("kuka_kr60_3");
  const robot::Arm arm = plan::make_arm(s.scene());
  const Pose X_B_base = krl_to_pose(*krl->base);
  const Pose X_flange_T = krl_to_pose(*krl->tool);
  const Pose X_BW = s.scene().robot().X_WB.inverse(Eigen::Isometry);
  ASSERT_EQ(krl->moves.size(), segments.size() + 1);
  std::size_t joint_moves = 0, lines = 0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const execute::Segment& seg = segments[k];
    const robot::Joints& q_end = seg.target;  // the programmed point (a blend passes near it)
    const KrlMove& mv = krl->moves[k + 1];
    const KrlPoint* pt = krl->find(mv.point);
    ASSERT_TRUE(pt != nullptr) << mv.point;
    const bool joint = !seg.cartesian && seg.path.size() > 1;
    EXPECT_EQ(mv.kind, joint ? "PTP" : "LIN") << "segment " << k << " (" << execute::to_string(seg.kind) << ")";
    EXPECT_EQ(mv.blended, seg.blend > 0.0) << mv.point;
    (joint ? joint_moves : lines) += 1;
    robot::Joints q{};
    if (pt->axis) {
      EXPECT_EQ(k + 1, segments.size()) << "only the move home is an E6AXIS";
      q = pt->joints;
    } else {
      const Pose X_BT = X_B_base * krl_to_pose(pt->frame);
      const Pose X_BT_traj = X_BW * arm.tcp_pose(q_end);
      EXPECT_LT(position_error(X_BT, X_BT_traj), 1e-5) << mv.point << " (0.01 mm)";
      EXPECT_LT(rotation_error(X_BT, X_BT_traj), deg_to_rad(0.001)) << mv.point << " (0.001°)";
      auto solved = joints_for(model, X_BT * X_flange_T.inverse() * X_flange_tool0(), pt->status, pt->turn);
      ASSERT_TRUE(solved.has_value()) << mv.point;
      q = *solved;
    }
    for (int a = 0; a < robot::kAxes; ++a) {
      EXPECT_NEAR(q[static_cast<std::size_t>(a)], q_end[static_cast<std::size_t>(a)], deg_to_rad(0.001))
          << mv.point << " A" << a + 1 << " (segment " << k << ", " << execute::to_string(seg.kind) << ")";
    }
  }
  EXPECT_GT(joint_moves, 0u);
  EXPECT_GT(lines, 0u);
}

TEST(KrlTrajectoryTest, WallPointsAreTheTrajectorySegmentEnds) { check_follows_trajectory(kWall); }
TEST(KrlTrajectoryTest, BeamsPointsAreTheTrajectorySegmentEnds) { check_follows_trajectory(kBeams); }

TEST(KrlStructureTest, HasTheUsualPartsAndGripperOutputs) {
  const session::Session s = make_session(kWall);
  Settings st;
  st.gripper_output = 7;
  st.speed_percent = 50;
  auto p = generate(s, Format::kKrl, st, Provenance{kWall.scene_file, ""});
  ASSERT_TRUE(p) << p.error().message();
  const std::string& src = p->files[0].text;
  for (const char* part : {"DEF brick_wall( )", ";FOLD INI", "BAS (#INITMOV,0 )", "$BASE = XMORTAR_BASE",
                           "$TOOL = XMORTAR_TOOL", "BAS (#VEL_PTP,50.0 )", "$VEL.CP = 1.000", "$APO.CDIS = 65.0 ; [mm] the blend radius checked at XP1", "PTP XP1 C_DIS ;", "LIN XP2 ;",
                           "$OUT[7] = TRUE", "$OUT[7] = FALSE", "WAIT SEC 0.50", "PTP XMORTAR_HOME", "END\r\n",
                           "examples/scenes/brick_wall.json", "Brick wall (paper, scenario 1)",
                           kWall.said}) {
    EXPECT_NE(src.find(part), std::string::npos) << part;
  }
  // It follows the trajectory: its blends by distance (C_DIS), none by the PTP percentage.
  EXPECT_EQ(src.find(" C_PTP ;"), std::string::npos);
  EXPECT_NE(src.find(" C_DIS ;"), std::string::npos);
  EXPECT_NE(src.find("approximated with C_DIS"), std::string::npos);
  const std::string& dat = p->files[1].text;
  EXPECT_NE(dat.find("DECL E6AXIS XMORTAR_HOME={A1 0.00000,A2 -90.00000,A3 90.00000,A4 0.00000,A5 90.00000,A6 0.00000"),
            std::string::npos);
  // The scene's 200 mm tool along the approach axis is X 200 in KUKA's $FLANGE frame.
  EXPECT_NE(dat.find("DECL FRAME XMORTAR_TOOL={X 200.0000,Y 0.0000,Z 0.0000,A 0.00000,B 90.00000,C 0.00000}"),
            std::string::npos);
  EXPECT_NE(dat.find("ENDDAT"), std::string::npos);
}

// A small block on another on a tabletop: the jaws open only 10 mm beyond its sides, and the
// program says how far in the gripper action's comment (text.cpp's gripper_words, which the RAPID
// and URScript writers share; the paper's wide bricks keep the plain "open the gripper": their
// golden files above).
TEST(GripperWidthTest, JawsOpenLessThanFullyAreStatedInTheProgram) {
  const Scenario blocks{"blocks", "tests/data/scenes_gen9c/only_table.json",
                        R"([{"op":"STACK","target":"Work_Table","objects":["purple_block","black_block"]}])",
                        "put the black block on the purple one"};
  const session::Session s = make_session(blocks);
  ASSERT_EQ(s.plan().layout.placements.size(), 1u);
  auto p = generate(s, Format::kKrl, Settings{}, Provenance{blocks.scene_file, ""});
  ASSERT_TRUE(p) << p.error().message();
  const std::string& src = p->files[0].text;
  // The black block is 50 mm wide: closed on it, open 2 × 10 mm wider to let it go.
  EXPECT_NE(src.find("= TRUE ; close the gripper on 50.0 mm between the jaws"), std::string::npos) << src;
  EXPECT_NE(src.find("= FALSE ; open the gripper to 70.0 mm between the jaws"), std::string::npos) << src;
}

// ---- The approval gate and the preflight

TEST(ApprovalTest, AnUnapprovedPlanIsNotExported) {
  const session::Session s = make_session(kWall, /*approve=*/false);
  auto p = generate(s, Format::kKrl, Settings{});
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code(), ErrorCode::kRejected);
  EXPECT_NE(p.error().message().find("has not been approved"), std::string::npos) << p.error().message();
}

TEST(ApprovalTest, ChangingThePlanWithdrawsTheApproval) {
  session::Session s = make_session(kWall);
  ASSERT_TRUE(s.approved());
  s.apply(nlohmann::json::parse(R"([{"op":"RESET"}])"), "start over", "test");
  EXPECT_FALSE(generate(s, Format::kJson, Settings{}));
}

TEST(PreflightTest, SpeedOverTheLimitIsRefusedInPlainWords) {
  const session::Session s = make_session(kWall);
  Settings st;
  st.speed_percent = 150;
  const Preflight pf = preflight(s, Format::kKrl, st);
  ASSERT_FALSE(pf.ok());
  EXPECT_NE(pf.errors().front().find("The speed 150.0% is over the limits"), std::string::npos) << pf.errors().front();
  auto p = generate(s, Format::kKrl, st);
  ASSERT_FALSE(p);
  EXPECT_EQ(p.error().code(), ErrorCode::kInfeasible);
}

TEST(PreflightTest, NamesKrlCannotHoldAreRefused) {
  const session::Session s = make_session(kWall);
  Settings st;
  st.program_name = "a_program_name_far_too_long_for_krl";
  Preflight pf = preflight(s, Format::kKrl, st);
  ASSERT_FALSE(pf.ok());
  EXPECT_NE(pf.errors().front().find("KRL names hold at most 24"), std::string::npos) << pf.errors().front();
  // The same name is fine in JSON.
  EXPECT_TRUE(preflight(s, Format::kJson, st).ok());
  st.program_name = "9lives";
  pf = preflight(s, Format::kKrl, st);
  ASSERT_FALSE(pf.ok());
  EXPECT_NE(pf.errors().front().find("cannot start with a digit"), std::string::npos);
}

TEST(PreflightTest, GripperOutputMustExist) {
  const session::Session s = make_session(kWall);
  Settings st;
  st.gripper_output = 0;
  const Preflight pf = preflight(s, Format::kKrl, st);
  ASSERT_FALSE(pf.ok());
  EXPECT_NE(pf.errors().front().find("$OUT numbers run from 1 to 4096"), std::string::npos);
  // The preflight speaks mortar's one diagnostics type: each finding names what it is about.
  ASSERT_FALSE(pf.items().empty());
  EXPECT_EQ(pf.items().front().path, "settings.gripper_output");
  EXPECT_EQ(pf.lines().front(), "settings.gripper_output: " + pf.errors().front());
}

TEST(PreflightTest, PaperScenariosPassAtTheDefaultSpeed) {
  for (const Scenario* sc : {&kWall, &kBeams}) {
    const session::Session s = make_session(*sc);
    const Preflight pf = preflight(s, Format::kKrl, Settings{}, Provenance{sc->scene_file, ""});
    EXPECT_TRUE(pf.ok()) << sc->name << ": " << (pf.ok() ? "" : pf.errors().front());
  }
}

TEST(PreflightTest, AnEmptyPlanHasNothingToExport) {
  const session::Session s(mortar::testing::load_scene(kWall.scene_file));
  const Preflight pf = preflight(s, Format::kCsv, Settings{});
  ASSERT_FALSE(pf.ok());
  EXPECT_NE(pf.errors().front().find("There is no plan to export yet"), std::string::npos);
}

// ---- Checksum

TEST(ChecksumTest, Fnv1aKnownValues) {
  // Published FNV-1a 64-bit test vectors.
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(ChecksumTest, SamePlanSameChecksumAndFormatsAgree) {
  const session::Session a = make_session(kWall);
  const session::Session b = make_session(kWall);
  EXPECT_EQ(plan_checksum(a), plan_checksum(b));
  EXPECT_NE(plan_checksum(a), plan_checksum(make_session(kBeams)));
  auto json = generate(a, Format::kJson, Settings{});
  ASSERT_TRUE(json);
  EXPECT_EQ(nlohmann::json::parse(json->files[0].text)["checksum"], plan_checksum(a));
}

TEST(WriteTest, WritesEveryFileIntoTheFolder) {
  const session::Session s = make_session(kBeams);
  auto p = generate(s, Format::kKrl, Settings{}, Provenance{kBeams.scene_file, ""});
  ASSERT_TRUE(p);
  const auto dir = std::filesystem::temp_directory_path() / "mortar_export_test" / "nested";
  std::filesystem::remove_all(dir.parent_path());
  ASSERT_TRUE(write_program(*p, dir.string()).has_value());
  EXPECT_EQ(read_text((dir / "timber_beams.src").string()), p->files[0].text);
  EXPECT_EQ(read_text((dir / "timber_beams.dat").string()), p->files[1].text);
  std::filesystem::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace mortar::robot_program
