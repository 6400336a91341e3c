// Verifies export/rapid.hpp on its own: the RAPID reader against a module written here by hand
// (positions in mm, quaternions real part first, jointtargets in degrees, the zone and the
// gripper), its refusals naming the line, and confdata against the ABB definitions quoted in the
// header (cf = floor(angle / 90°); cfx bit 1 = axis 5 negative).
#include "mortar/export/rapid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mortar/robot/registry.hpp"

namespace mortar::robot_program {
namespace {

const char* kModule =
    "MODULE wall_test\r\n"
    "  ! plan checksum fnv1a64:0123456789abcdef\r\n"
    "  PERS tooldata tMortar := [TRUE, [[0, 0, 200], [1, 0, 0, 0]], [2, [0, 0, 100], [1, 0, 0, 0], 0, 0, 0]];\r\n"
    "  PERS wobjdata wobjMortar := [FALSE, TRUE, \"\", [[1000, -500, 0], [0.7071068, 0, 0, 0.7071068]], [[0, 0, 0], [1, 0, 0, 0]]];\r\n"
    "  CONST jointtarget jHome := [[0, 0, 0, 0, 90, 0], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];\r\n"
    "  CONST robtarget p1 := [[100, 200, 300], [0, 1, 0, 0], [-1, 0, 2, 1], [9E9, 9E9, 9E9, 9E9, 9E9, 9E9]];\r\n"
    "  PROC main()\r\n"
    "    MoveAbsJ jHome, v500, fine, tMortar;\r\n"
    "    MoveJ p1, v500, zMortar, tMortar \\WObj:=wobjMortar;\r\n"
    "    SetDO doGripper, 1;  ! close\r\n"
    "    MoveL p1, v200, fine, tMortar \\WObj:=wobjMortar;\r\n"
    "    SetDO doGripper, 0;\r\n"
    "  ENDPROC\r\n"
    "ENDMODULE\r\n";

TEST(RapidReader, ReadsAHandWrittenModule) {
  auto p = read_rapid(kModule);
  ASSERT_TRUE(p) << p.error().message();
  EXPECT_EQ(p->module, "wall_test");
  EXPECT_EQ(p->checksum, "fnv1a64:0123456789abcdef");
  ASSERT_TRUE(p->tool && p->wobj);
  EXPECT_LT((p->tool->translation() - Vec3(0, 0, 0.2)).norm(), 1e-12);  // [mm] → [m]
  // The work object: 1 m along x, −0.5 m along y, turned 90° about z (q = cos 45°, 0, 0, sin 45°).
  EXPECT_LT((p->wobj->translation() - Vec3(1.0, -0.5, 0)).norm(), 1e-12);
  EXPECT_LT((p->wobj->linear() * Vec3::UnitX() - Vec3::UnitY()).norm(), 1e-6);
  ASSERT_EQ(p->targets.count("jHome"), 1u);
  EXPECT_TRUE(p->targets.at("jHome").joint);
  EXPECT_NEAR(p->targets.at("jHome").joints[4], kPi / 2, 1e-12);  // [deg] → [rad]
  const RapidTarget& t = p->targets.at("p1");
  EXPECT_FALSE(t.joint);
  EXPECT_LT((t.pose.translation() - Vec3(0.1, 0.2, 0.3)).norm(), 1e-12);
  EXPECT_LT((t.pose.linear() * Vec3::UnitZ() - Vec3(0, 0, -1)).norm(), 1e-12);  // q = (0, 1, 0, 0): 180° about x
  EXPECT_EQ(t.conf, (RapidConf{-1, 0, 2, 1}));
  ASSERT_EQ(p->moves.size(), 3u);
  EXPECT_EQ(p->moves[0].kind, "MoveAbsJ");
  EXPECT_EQ(p->moves[1].kind, "MoveJ");
  EXPECT_EQ(p->moves[1].zone, "zMortar");
  EXPECT_EQ(p->moves[2].zone, "fine");
  EXPECT_EQ(p->gripper, (std::vector<bool>{true, false}));
}

TEST(RapidReader, RefusalsNameTheLine) {
  auto no_module = read_rapid("  SetDO doGripper, 1;\n");
  ASSERT_FALSE(no_module);
  EXPECT_EQ(no_module.error().code(), ErrorCode::kBadInput);
  EXPECT_NE(no_module.error().message().find("no MODULE"), std::string::npos) << no_module.error().message();
  auto undeclared = read_rapid("MODULE m\n  MoveL p9, v200, fine, tMortar;\nENDMODULE\n");
  ASSERT_FALSE(undeclared);
  EXPECT_EQ(undeclared.error().message(), "RAPID line 2: MoveL to p9, which is not declared above");
  auto short_target = read_rapid("MODULE m\n  CONST robtarget p1 := [[1, 2, 3], [1, 0, 0, 0]];\nENDMODULE\n");
  ASSERT_FALSE(short_target);
  EXPECT_EQ(short_target.error().message(), "RAPID line 2: robtarget p1 has 7 numbers");
}

TEST(RapidConf, QuarterTurnsAndTheWristBit) {
  const robot::RobotModel& abb = robot::robot_model("abb_irb4600_60_205");
  const auto deg = [](double a) { return deg_to_rad(a); };
  robot::Joints q{deg(100), deg(-20), deg(30), deg(-10), deg(45), deg(190)};
  RapidConf c = rapid_conf(abb, q);
  EXPECT_EQ(c.cf1, 1);   // 100° is in the second quarter turn
  EXPECT_EQ(c.cf4, -1);  // −10°: the first quarter below 0
  EXPECT_EQ(c.cf6, 2);   // 190°
  EXPECT_EQ(c.cfx & 1, 0);
  q[4] = deg(-45);  // axis 5 negative sets bit 1 and nothing else
  const RapidConf flipped = rapid_conf(abb, q);
  EXPECT_EQ(flipped.cfx, c.cfx + 1);
  EXPECT_EQ(flipped.cf1, c.cf1);
  q[5] = deg(-270);
  EXPECT_EQ(rapid_conf(abb, q).cf6, -3);
  // Turning axis 1 does not move the wrist relative to the arm: bits 4 and 2 stay.
  robot::Joints turned = q;
  turned[0] = deg(-150);
  EXPECT_EQ(rapid_conf(abb, turned).cfx, rapid_conf(abb, q).cfx);
  EXPECT_EQ(rapid_conf(abb, turned).cf1, -2);
}

}  // namespace
}  // namespace mortar::robot_program
