// A generated scene of 1,000 half-scale bricks (0.05 × 0.025 × 0.025 m) in 100 piles of 10 on a
// supply table, and a long low work table in front of the robot for a 25-course wall of 40 — the
// plan of bench/execute_bench.cpp's BM_PlanTrajectory/2, said in words.
import { writeFileSync } from 'node:fs';

export const THOUSAND_SAY = 'Pick the bricks from Supply and stack them as a wall on Work with 25 layers, 40 bricks per layer.';

export function thousandBrickScene() {
  const brick = [0.05, 0.025, 0.025];
  const objects = [
    { name: 'Supply', type: 'table', size: [0.8, 0.6, 0.6], pose: { xyz: [0.4, -1.2, 0.3], rpy_deg: [0, 0, 0] }, color: 'grey' },
    { name: 'Work', type: 'table', size: [2.2, 0.4, 0.5], pose: { xyz: [0, 1.1, 0.25], rpy_deg: [0, 0, 0] }, color: 'grey' },
  ];
  let n = 0;
  for (let ix = 0; ix < 10; ++ix) {
    for (let iy = 0; iy < 10; ++iy) {
      for (let level = 0; level < 10; ++level) {
        const xyz = [0.04 + 0.08 * ix, -1.47 + 0.06 * iy, 0.6 + brick[2] * (level + 0.5)].map((x) => Math.round(x * 1e6) / 1e6);
        objects.push({ name: `brick_${++n}`, type: 'brick', size: brick, pose: { xyz, rpy_deg: [0, 0, 0] }, color: 'red', mass: 0.06 });
      }
    }
  }
  return {
    name: '1,000-brick wall',
    robot: { model: 'kuka_kr60_3', base: { xyz: [0, 0, 0], rpy_deg: [0, 0, 0] }, tool: { xyz: [0, 0, 0.2], rpy_deg: [0, 0, 0] } },
    objects,
  };
}

export function writeThousandBrickScene(path) {
  writeFileSync(path, JSON.stringify(thousandBrickScene(), null, 1));
  return path;
}
