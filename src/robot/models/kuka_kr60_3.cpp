// The KUKA KR 60-3, the paper's robot.
//
// Sources (gathered in the shared spec KUKA_KR60_3.md):
// - KUKA KR 60-3 datasheet figures (payload 60 kg, reach 2033 mm to the wrist point, axis ranges
//   and speeds), quoted in several public places;
// - the ARTE robotics toolbox, robots/KUKA/KR60_3/parameters.m (link lengths);
// - the kinematic pattern shared by the KUKA models in ROS-Industrial's kuka_experimental
//   (URDF joint axes, `tool0` with z along the approach direction).
// Link lengths are given in the OPW convention of Brandstötter, Angerer, Hofbaur, "An analytical
// solution of the inverse kinematics problem of industrial serial manipulators with an
// ortho-parallel basis and a spherical wrist", Austrian Robotics Workshop 2014.
//
// Note: the A2 range −135°…+35° is the one figure not read directly from a datasheet. The ARTE
// toolbox lists the range with the opposite sign convention; the spec keeps −135°…+35° in the
// controller convention used here, and so do we.
//
// Solids: sized to the real arm's proportions (KUKA KR 60-3 dimension drawing: base roughly
// 0.7 m square, rotating column about 0.6 m, link arm and forearm tubes about 0.28 m and 0.22 m
// across), rounded up so that the model errs on the side of the real arm being smaller.
#include "models.hpp"

namespace mortar::robot::models {

RobotDescription kuka_kr60_3() {
  RobotDescription d;
  d.model = "kuka_kr60_3";
  d.title = "KUKA KR 60-3";
  d.language = "krl";
  d.payload = 60.0;
  d.solver = Solver::kOpw;
  d.opw = OpwParameters{
      .a1 = 0.350,   // [m]
      .a2 = -0.145,  // [m]
      .b = 0.0,      // [m]
      .c1 = 0.815,   // [m]
      .c2 = 0.850,   // [m]
      .c3 = 0.820,   // [m]
      .c4 = 0.170,   // [m]
      // model angle = sign · controller angle − offset
      .offsets = {0.0, deg_to_rad(-90.0), 0.0, 0.0, 0.0, 0.0},  // [rad]
      .signs = {-1.0, 1.0, 1.0, -1.0, 1.0, -1.0},
  };
  // {min, max} [rad], max speed [rad/s] from the datasheet (A2 range: see the note above).
  // KUKA publishes no axis accelerations; these reach each axis's top speed in 0.5 s, well
  // inside what the arm does with a 60 kg payload.
  d.limits = {{
      {deg_to_rad(-185.0), deg_to_rad(185.0), deg_to_rad(128.0), deg_to_rad(256.0)},  // A1
      {deg_to_rad(-135.0), deg_to_rad(35.0), deg_to_rad(102.0), deg_to_rad(204.0)},   // A2
      {deg_to_rad(-120.0), deg_to_rad(158.0), deg_to_rad(128.0), deg_to_rad(256.0)},  // A3
      {deg_to_rad(-350.0), deg_to_rad(350.0), deg_to_rad(260.0), deg_to_rad(520.0)},  // A4
      {deg_to_rad(-119.0), deg_to_rad(119.0), deg_to_rad(245.0), deg_to_rad(490.0)},  // A5
      {deg_to_rad(-350.0), deg_to_rad(350.0), deg_to_rad(322.0), deg_to_rad(644.0)},  // A6
  }};
  d.home = {0.0, deg_to_rad(-90.0), deg_to_rad(90.0), 0.0, deg_to_rad(90.0), 0.0};  // KUKA home

  // The URDF joints of the spec (controller angle = joint angle).
  d.joints = {{
      {"A1", Vec3(0, 0, 0.815), Vec3(0, 0, -1)},
      {"A2", Vec3(0.350, 0, 0), Vec3(0, 1, 0)},
      {"A3", Vec3(0.850, 0, 0), Vec3(0, 1, 0)},
      {"A4", Vec3(0.820, 0, 0.145), Vec3(-1, 0, 0)},
      {"A5", Vec3(0, 0, 0), Vec3(0, 1, 0)},
      {"A6", Vec3(0, 0, 0), Vec3(-1, 0, 0)},
  }};
  d.X_6F = make_pose(Vec3(0.170, 0, 0), Vec3(0, kPi / 2, 0));  // tool0: z along frame 6's x

  auto& s = d.solids;
  // Frame 0, fixed: the base plate and foot, 0.30 m high.
  s.push_back(box("base", "the base", 0, Vec3(0, 0, 0.150), Vec3(0.70, 0.70, 0.30)));
  // Frame 1 (turns with A1, origin at the A2 height): the rotating column and the shoulder
  // housing around the A2 axis 0.35 m out.
  s.push_back(box("column", "the rotating column", 1, Vec3(0.08, 0, -0.26), Vec3(0.62, 0.56, 0.50)));
  s.push_back(capsule_y("shoulder", "the shoulder", 1, -0.18, 0.18, 0.350, 0, 0.17));
  // Frame 2 (at A2): the link arm, 0.85 m from A2 to A3.
  s.push_back(capsule_x("link_arm", "the link arm", 2, 0.0, 0.850, 0, 0, 0.14));
  // Frame 3 (at A3): the elbow housing with the wrist motors behind it, and the forearm tube on
  // the A4 axis (0.145 m above A3) up to the wrist. The tube is round about A4, so it can ride
  // in frame 3 although the real one turns with A4.
  s.push_back(box("elbow", "the elbow", 3, Vec3(-0.04, 0, 0.10), Vec3(0.42, 0.32, 0.40)));
  s.push_back(capsule_x("forearm", "the forearm", 3, 0.15, 0.64, 0, 0.145, 0.11));
  // Frame 4 (wrist centre, turns with A4): the fork that carries A5.
  s.push_back(box("wrist", "the wrist", 4, Vec3(-0.05, 0, 0), Vec3(0.22, 0.22, 0.17)));
  // Frame 5 (turns with A5): the hand between A5 and the flange, its cap stopping short of the
  // flange disc (so that with no tool the flange face is the robot's lowest point).
  s.push_back(capsule_x("hand", "the wrist", 5, 0.0, 0.05, 0, 0, 0.075));
  // Frame 6 (turns with A6): the flange disc (ISO 9409-1-125: 125 mm across).
  s.push_back(box("flange", "the flange", 6, Vec3(0.150, 0, 0), Vec3(0.04, 0.125, 0.125)));

  d.default_tool = make_pose(Vec3(0, 0, 0.20));  // the paper's gripper
  d.max_tcp_speed = 2.0;                          // $VEL_MA.CP [m/s]
  d.sources =
      "KUKA KR 60-3 datasheet (payload, reach, axis ranges and speeds); ARTE toolbox "
      "robots/KUKA/KR60_3/parameters.m (link lengths); ROS-Industrial kuka_experimental "
      "(URDF axis pattern, tool0). The A2 range -135..+35 deg is not read from a datasheet.";
  return d;
}

}  // namespace mortar::robot::models
