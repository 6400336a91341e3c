// The scene's robot in 3D, built from the robot description the server sends (the same
// geometry the collision model uses: robot::RobotGeometry::to_json(), plus home_deg and the
// axes' limits and speeds). The chain follows the robot's URDF joints: frame i = frame i-1 ·
// translate(origin_i) · rotate(origin_rpy_i) · rotate(axis_i, q_i), frame 7 is the flange
// tool0, the TCP is tool0 · tool. Controller angle = joint angle. No robot's numbers live here.
import * as THREE from 'three';
import { poseToMatrix } from './pose.js';

const DEG = Math.PI / 180;

const COLORS = { arm: 0xf07800, base: 0x3b3f46, gripper: 0x5b636e, jaw: 0x9aa3ad };

// The one place that reads the geometry description.
export function robotFromGeometry(geometry) {
  const root = new THREE.Group();
  root.name = 'robot';
  root.matrixAutoUpdate = false;
  poseToMatrix(geometry.base || { xyz: [0, 0, 0] }, root.matrix);

  const frames = [root];
  const joints = [];
  for (let i = 1; i < geometry.frames.length; ++i) {
    const f = geometry.frames[i];
    const g = new THREE.Group();
    g.name = f.name;
    frames[f.parent].add(g);
    if (f.joint === 'revolute') {
      g.position.fromArray(f.origin_xyz);
      const [r, p, y] = (f.origin_rpy_deg || [0, 0, 0]).map((v) => v * DEG);
      const fixed = new THREE.Quaternion().setFromEuler(new THREE.Euler(r, p, y, 'ZYX'));  // Rz·Ry·Rx
      joints.push({ group: g, fixed, axis: new THREE.Vector3().fromArray(f.axis).normalize() });
    } else {
      const m = poseToMatrix(f.pose);
      m.decompose(g.position, g.quaternion, g.scale);
    }
    frames.push(g);
  }
  const flange = frames[frames.length - 1];
  const tcp = new THREE.Group();
  tcp.name = 'tcp';
  poseToMatrix(geometry.tool).decompose(tcp.position, tcp.quaternion, tcp.scale);
  flange.add(tcp);

  const materials = {};
  const material = (key) =>
    (materials[key] ||= new THREE.MeshStandardMaterial({ color: COLORS[key], roughness: 0.55, metalness: 0.15 }));
  const jaws = [];
  for (const s of geometry.solids) {
    let mesh;
    const key = s.gripper ? (s.name.startsWith('jaw') ? 'jaw' : 'gripper') : s.frame === 0 ? 'base' : 'arm';
    if (s.shape === 'box') {
      mesh = new THREE.Mesh(new THREE.BoxGeometry(...s.size), material(key));
      poseToMatrix(s.pose).decompose(mesh.position, mesh.quaternion, mesh.scale);
    } else {
      // A capsule's axis is its local z; three's CapsuleGeometry runs along y.
      const holder = new THREE.Group();
      poseToMatrix(s.pose).decompose(holder.position, holder.quaternion, holder.scale);
      const inner = new THREE.Mesh(new THREE.CapsuleGeometry(s.radius, s.length, 6, 16), material(key));
      inner.rotation.x = Math.PI / 2;
      holder.add(inner);
      mesh = holder;
    }
    mesh.name = s.name;
    frames[s.frame].add(mesh);
    if (s.name.startsWith('jaw')) jaws.push({ mesh, x: mesh.position.x });
  }

  const home = geometry.home_deg.slice();
  const turn = new THREE.Quaternion();
  const robot = {
    object: root,
    tcp,
    title: geometry.title,
    home,
    jointsDeg: home.slice(),
    // Poses the arm (controller angles in degrees).
    setJoints(deg) {
      for (let i = 0; i < joints.length; ++i) {
        turn.setFromAxisAngle(joints[i].axis, deg[i] * DEG);
        joints[i].group.quaternion.copy(joints[i].fixed).multiply(turn);
      }
      this.jointsDeg = deg.slice();
      root.updateMatrixWorld(true);
    },
    // The jaws at `opening` [m] (their inner faces from the TCP axis) where the trajectory gives
    // it (docs/ROBOTS.md, "The gripper"); else closed in toward the TCP axis while carrying.
    setGripper(closed, opening = 0) {
      const thick = geometry.gripper ? geometry.gripper.jaw_thickness : 0;
      for (const j of jaws) {
        if (opening > 0 && thick > 0) j.mesh.position.x = Math.sign(j.x) * (opening + thick / 2);
        else j.mesh.position.x = closed ? j.x * 0.55 : j.x;
      }
    },
    // The TCP in the world for controller angles `deg` (does not move the drawn arm for long).
    tcpMatrix(deg) {
      const keep = this.jointsDeg;
      this.setJoints(deg);
      const m = tcp.matrixWorld.clone();
      this.setJoints(keep);
      return m;
    },
  };
  robot.setJoints(home);
  return robot;
}
