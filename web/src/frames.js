// The frame words drawn in 3D (CONTRACT §2): the target surface's front/back/left/right edges,
// a compass (north = world +y, east = +x), the robot's forward (base +x), and, for a moment after a
// refinement, an arrow of the move in the frame it was meant in.
import * as THREE from 'three';

// A text label that always faces the camera, `height` metres tall.
export function textSprite(text, { height = 0.07, color = '#1d2430', background = 'rgba(255,255,255,0.85)' } = {}) {
  const px = 48;
  const c = document.createElement('canvas');
  const ctx = c.getContext('2d');
  ctx.font = `600 ${px}px system-ui, sans-serif`;
  const w = Math.ceil(ctx.measureText(text).width) + px * 0.6;
  c.width = w;
  c.height = Math.ceil(px * 1.4);
  ctx.font = `600 ${px}px system-ui, sans-serif`;
  ctx.fillStyle = background;
  ctx.fillRect(0, 0, c.width, c.height);
  ctx.fillStyle = color;
  ctx.textBaseline = 'middle';
  ctx.fillText(text, px * 0.3, c.height / 2);
  const tex = new THREE.CanvasTexture(c);
  tex.colorSpace = THREE.SRGBColorSpace;
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: tex, depthTest: false, transparent: true }));
  sprite.scale.set(height * (c.width / c.height), height, 1);
  sprite.renderOrder = 20;
  sprite.userData.text = text;
  return sprite;
}

function dispose(group) {
  group.traverse((o) => {
    if (o.material) { if (o.material.map) o.material.map.dispose(); o.material.dispose(); }
    if (o.geometry) o.geometry.dispose();
  });
  group.clear();
}

// The table a placement stands on: the one whose top footprint holds the point, highest top first.
export function tableUnder(tables, xyz) {
  let best = null;
  for (const t of tables) {
    const local = new THREE.Vector3().fromArray(xyz).applyMatrix4(t.matrix.clone().invert());
    const [sx, sy] = t.o.size;
    const top = t.o.pose.xyz[2] + t.o.size[2] / 2;
    if (Math.abs(local.x) <= sx / 2 + 1e-6 && Math.abs(local.y) <= sy / 2 + 1e-6 && xyz[2] >= top - 1e-3) {
      if (!best || top > best.top) best = { t, top };
    }
  }
  return best ? best.t : null;
}

export function createFrames(scene) {
  const group = new THREE.Group();
  group.name = 'frame-words';
  scene.add(group);
  const edges = new THREE.Group();
  const compass = new THREE.Group();
  const robotFwd = new THREE.Group();
  const move = new THREE.Group();
  group.add(edges, compass, robotFwd, move);
  let labels = [];  // {text, position}
  let moveUntil = 0;

  // Edge words on the target's top surface, in its own frame (front = −y, left = −x).
  function setTarget(table) {
    dispose(edges);
    labels = labels.filter((l) => l.kind !== 'edge');
    if (!table) return;
    const [sx, sy, sz] = table.o.size;
    const m = table.matrix;  // the table's pose (no scale)
    const at = (x, y) => new THREE.Vector3(x, y, sz / 2 + 0.02).applyMatrix4(m);
    for (const [word, x, y] of [['front', 0, -sy / 2], ['back', 0, sy / 2], ['left', -sx / 2, 0], ['right', sx / 2, 0]]) {
      const s = textSprite(word, { height: 0.09, color: '#7a3b00' });
      s.position.copy(at(x * 0.92, y * 0.85));
      s.name = `edge-${word}`;
      edges.add(s);
      labels.push({ kind: 'edge', text: word, position: s.position.clone() });
    }
  }

  function arrow(from, dir, length, color, label) {
    const g = new THREE.Group();
    const a = new THREE.ArrowHelper(dir.clone().normalize(), from, length, color, Math.min(0.12, length * 0.3), Math.min(0.07, length * 0.18));
    a.line.material.depthTest = false;
    a.cone.material.depthTest = false;
    a.renderOrder = 19;
    g.add(a);
    if (label) {
      const s = textSprite(label, { height: 0.1 });
      s.position.copy(from).add(dir.clone().normalize().multiplyScalar(length + 0.12));
      g.add(s);
    }
    return g;
  }

  // A compass beside the cell (floor level), and the robot's forward at its base.
  function setCell(bounds, robotBase) {
    dispose(compass);
    dispose(robotFwd);
    labels = labels.filter((l) => l.kind === 'edge');
    const o = new THREE.Vector3(bounds.max.x + 0.4, bounds.min.y - 0.1, 0.01);
    compass.add(arrow(o, new THREE.Vector3(0, 1, 0), 0.45, 0x2a62c9, 'N'));
    compass.add(arrow(o, new THREE.Vector3(1, 0, 0), 0.3, 0x6b7584, 'E'));
    labels.push({ kind: 'compass', text: 'N', position: o.clone().add(new THREE.Vector3(0, 0.57, 0)) });
    const base = new THREE.Vector3().setFromMatrixPosition(robotBase).setZ(0.02);
    const fwd = new THREE.Vector3(1, 0, 0).transformDirection(robotBase).setZ(0).normalize();
    robotFwd.add(arrow(base.clone().add(fwd.clone().multiplyScalar(0.35)), fwd, 0.45, 0xe8760c, 'robot forward'));
    labels.push({ kind: 'robot', text: 'robot forward', position: base.clone().add(fwd.clone().multiplyScalar(0.92)) });
  }

  // The move a refinement made, from where the structure was to where it is, for `seconds`.
  function showMove(from, to, text, seconds = 3) {
    dispose(move);
    const d = new THREE.Vector3().subVectors(to, from);
    if (d.length() < 1e-4) return false;
    const lift = new THREE.Vector3(0, 0, 0.15);
    move.add(arrow(from.clone().add(lift), d, d.length(), 0xd4145a, text));
    move.visible = true;
    moveUntil = performance.now() + seconds * 1000;
    return true;
  }

  // True while something changed that needs a frame drawn (the move arrow fading out).
  function update(now) {
    if (move.visible && moveUntil && now > moveUntil) {
      move.visible = false;
      moveUntil = 0;
      return true;
    }
    return false;
  }

  return {
    setTarget, setCell, showMove, update,
    get labels() { return labels.map((l) => ({ kind: l.kind, text: l.text, position: l.position.toArray() })); },
    get moveShown() { return move.visible && move.children.length > 0; },
  };
}
