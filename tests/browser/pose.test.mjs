// Verifies the studio's pose maths (web/src/pose.js) against CONTRACT §1: R = Rz(yaw)·Ry(pitch)·Rx(roll)
// from rpy_deg, so an object turned about z (an ARC's bricks, tangent to the curve) is drawn
// turned: its box's x axis scaled by its length points along the yaw. No browser is needed.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import * as THREE from '../../web/node_modules/three/build/three.module.js';
import { boxMatrix, poseToMatrix } from '../../web/src/pose.js';

const near = (a, b, what) => assert.ok(Math.abs(a - b) < 1e-9, `${what}: ${a} is not ${b}`);

test('a yawed box is drawn along its yaw', () => {
  for (const yaw of [0, 7.5, 37.5, 90, 172.5, -135]) {
    const m = boxMatrix({ xyz: [1.2, -0.4, 0.78], rpy_deg: [0, 0, yaw] }, [0.2, 0.08, 0.06]);
    const e = m.elements;  // column-major
    const a = (yaw * Math.PI) / 180;
    near(e[0], 0.2 * Math.cos(a), `x axis, x (yaw ${yaw})`);
    near(e[1], 0.2 * Math.sin(a), `x axis, y (yaw ${yaw})`);
    near(e[4], -0.08 * Math.sin(a), `y axis, x (yaw ${yaw})`);
    near(e[5], 0.08 * Math.cos(a), `y axis, y (yaw ${yaw})`);
    near(e[10], 0.06, `z axis (yaw ${yaw})`);
    near(e[12], 1.2, 'position x');
  }
});

test('rpy is Rz(yaw)·Ry(pitch)·Rx(roll)', () => {
  const m = poseToMatrix({ xyz: [0, 0, 0], rpy_deg: [10, 20, 30] });
  const d = Math.PI / 180;
  const want = new THREE.Matrix4().makeRotationZ(30 * d)
    .multiply(new THREE.Matrix4().makeRotationY(20 * d))
    .multiply(new THREE.Matrix4().makeRotationX(10 * d));
  m.elements.forEach((v, i) => near(v, want.elements[i], `element ${i}`));
});
