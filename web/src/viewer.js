// The 3D view: the cell's objects at their true sizes and colours (instanced, so a plan of a
// thousand bricks animates smoothly), the robot posed by its joint angles, a ghost of the
// finished structure, the current step's target, the object at fault highlighted, and an
// orbit camera with presets, and the scene's zones (docs/SCENE.md: keep-out red, reduced-speed
// amber, translucent so the cell shows through). Rendering happens on demand, not every frame.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { createFrames, tableUnder } from './frames.js';
import { boxMatrix, poseToMatrix } from './pose.js';
import { robotFromGeometry } from './robot.js';
import { STEPS } from './timeline.js';

export const STEP_COLORS = {
  approach: '#3b82f6', descend: '#0891b2', grasp: '#8b5cf6', lift: '#16a34a', transfer: '#d97706', release: '#dc2626',
};
const BACKGROUND = 0xe9eef2;
const TYPE_COLORS = { table: '#8a8f96', brick: '#b5452f', beam: '#c89b5f', block: '#9aa4ae', pallet: '#a77b4f' };

// Zones: a translucent box with its edges, by kind.
export const ZONE_STYLES = {
  keep_out: { color: '#dc2626', opacity: 0.28 },
  reduced_speed: { color: '#f59e0b', opacity: 0.22 },
};

function colorOf(o) {
  const c = new THREE.Color();
  try {
    if (o.color) {
      c.setStyle(o.color.replace(/_/g, ''));
      return c;
    }
  } catch (_) { /* an unknown colour word: fall back to the type's */ }
  return c.setStyle(TYPE_COLORS[o.type] || '#9aa4ae');
}

export function createViewer(canvas) {
  THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  renderer.setClearColor(BACKGROUND);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
  camera.up.set(0, 0, 1);
  camera.position.set(4, -4, 3);
  const controls = new OrbitControls(camera, canvas);
  controls.target.set(0.3, 0, 0.7);
  controls.enableDamping = false;

  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(3, -4, 6);
  scene.add(sun);
  const grid = new THREE.GridHelper(8, 16, 0x9aa4ae, 0xc9d0d7);
  grid.rotation.x = Math.PI / 2;  // into the z = 0 floor
  scene.add(grid);
  const floor = new THREE.Mesh(new THREE.PlaneGeometry(8, 8), new THREE.MeshStandardMaterial({ color: 0xdfe4e9 }));
  floor.position.z = -0.001;
  scene.add(floor);

  const unitBox = new THREE.BoxGeometry(1, 1, 1);
  const frames = createFrames(scene);
  let targetTable = null; // the table the plan builds on (its front is where the default camera stands)
  let userMoved = false;  // the camera was turned by hand: a new plan does not move it back
  let viewName = 'target';
  const cell = new THREE.Group();
  scene.add(cell);
  let robot = null;
  let objects = [];     // scene objects: {o, kind: 'instance'|'table'|'mesh', index, matrix, group}
  let byName = new Map();
  let instanced = null; // every object that is not a table
  let objectLines = null; // their edges
  let ghost = null;
  let plan = { placements: [], motions: [] };
  let timeline = null;
  let carry = [];       // per placement: {obj, from, to, rel}
  let time = 0;
  let dirty = true;
  let highlightName = null;
  let zones = [];       // drawn zones: {z, mesh}

  // The current step: a marker at the target TCP and a line from the TCP to it.
  const marker = new THREE.Mesh(new THREE.SphereGeometry(0.035, 16, 12),
    new THREE.MeshBasicMaterial({ color: 0xffffff, depthTest: false, transparent: true, opacity: 0.9 }));
  marker.renderOrder = 10;
  marker.visible = false;
  scene.add(marker);
  const lineGeom = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
  const line = new THREE.Line(lineGeom, new THREE.LineBasicMaterial({ color: 0x111111, depthTest: false }));
  line.renderOrder = 10;
  line.visible = false;
  scene.add(line);
  // The object being handled now (outline) and the object at fault (red, seen through everything).
  const edges = new THREE.EdgesGeometry(unitBox);
  const handled = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x111111, depthTest: false }));
  handled.matrixAutoUpdate = false;
  handled.renderOrder = 11;
  handled.visible = false;
  scene.add(handled);
  const fault = new THREE.Group();
  fault.matrixAutoUpdate = false;
  fault.visible = false;
  const faultBox = new THREE.Mesh(unitBox, new THREE.MeshBasicMaterial({ color: 0xffd400, transparent: true, opacity: 0.6, depthTest: false }));
  faultBox.scale.setScalar(1.3);
  faultBox.renderOrder = 12;
  const faultEdges = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0xff0000, depthTest: false }));
  faultEdges.scale.setScalar(1.3);
  faultEdges.renderOrder = 13;
  fault.add(faultBox, faultEdges);
  scene.add(fault);

  function buildTable(o) {
    const g = new THREE.Group();
    const mat = new THREE.MeshStandardMaterial({ color: colorOf(o), roughness: 0.8 });
    const [sx, sy, sz] = o.size;
    const top = Math.min(0.05, sz * 0.1);
    const slab = new THREE.Mesh(unitBox, mat);
    slab.scale.set(sx, sy, top);
    slab.position.z = sz / 2 - top / 2;
    g.add(slab);
    const leg = Math.min(0.06, sx * 0.1, sy * 0.1);
    for (const ix of [-1, 1]) for (const iy of [-1, 1]) {
      const l = new THREE.Mesh(unitBox, mat);
      l.scale.set(leg, leg, sz - top);
      l.position.set(ix * (sx / 2 - leg / 2), iy * (sy / 2 - leg / 2), -top / 2);
      g.add(l);
    }
    g.matrixAutoUpdate = false;
    poseToMatrix(o.pose, g.matrix);
    return g;
  }

  function buildZone(z) {
    const style = ZONE_STYLES[z.kind] || ZONE_STYLES.keep_out;
    const g = new THREE.Group();
    g.name = `zone:${z.name}`;
    const box = new THREE.Mesh(unitBox, new THREE.MeshBasicMaterial({
      color: style.color, transparent: true, opacity: style.opacity, depthWrite: false, side: THREE.DoubleSide }));
    box.renderOrder = 5;  // after the opaque cell, so it tints what stands inside
    const lines = new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: style.color }));
    g.add(box, lines);
    g.matrixAutoUpdate = false;
    boxMatrix(z.pose, z.size, g.matrix);
    return { z, group: g, style };
  }

  // Every brick's and beam's edges, so a wall shows its joints instead of one block: one
  // instanced LineSegments drawing the unit box's 12 edges per object, placed by the same
  // instance matrices as the boxes (a single draw call for any number of objects).
  const edgeMaterial = new THREE.ShaderMaterial({
    uniforms: { color: { value: new THREE.Color(0x2a1a14) }, opacity: { value: 0.85 } },
    vertexShader: `attribute mat4 boxMatrix;
      void main() { gl_Position = projectionMatrix * modelViewMatrix * boxMatrix * vec4(position, 1.0); }`,
    fragmentShader: `uniform vec3 color; uniform float opacity;
      void main() { gl_FragColor = vec4(color, opacity); }`,
    transparent: true,
  });
  function objectEdges(mesh, count) {
    const g = new THREE.InstancedBufferGeometry();
    g.setAttribute('position', edges.getAttribute('position'));
    g.setAttribute('boxMatrix', mesh.instanceMatrix);  // shared: moves with the boxes
    g.instanceCount = count;
    const lines = new THREE.LineSegments(g, edgeMaterial);
    lines.name = 'object-edges';
    lines.frustumCulled = false;
    return lines;
  }

  // An object that names a mesh: its triangles (in its own frame, from the server), drawn at
  // `matrix` (its pose; its box's size is not applied).
  function buildMesh(o, m) {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(m.vertices, 3));
    g.setIndex(m.triangles);
    g.computeVertexNormals();
    const mesh = new THREE.Mesh(g, new THREE.MeshStandardMaterial({ color: colorOf(o), roughness: 0.7, flatShading: true, side: THREE.DoubleSide }));
    mesh.name = `mesh:${o.name}`;
    mesh.matrixAutoUpdate = false;
    poseToMatrix(o.pose, mesh.matrix);
    return mesh;
  }
  // A box matrix (pose · size) as the pose alone, for a mesh drawn in its object's frame.
  function placeMesh(e, boxMatrixNow) {
    const s = e.o.size;
    e.group.matrix.copy(boxMatrixNow).multiply(new THREE.Matrix4().makeScale(1 / s[0], 1 / s[1], 1 / s[2]));
    e.group.matrixWorldNeedsUpdate = true;
  }

  function setCell(sceneJson, geometry, meshes = {}) {
    cell.clear();
    objects = [];
    byName = new Map();
    const movable = sceneJson.objects.filter((o) => o.type !== 'table' && !meshes[o.name]);
    // The faces sit a little behind their edges (polygon offset), so the edge lines always win.
    instanced = new THREE.InstancedMesh(unitBox, new THREE.MeshStandardMaterial({
      roughness: 0.7, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }), Math.max(1, movable.length));
    instanced.count = movable.length;
    instanced.name = 'objects';
    let k = 0;
    for (const o of sceneJson.objects) {
      const entry = { o, matrix: boxMatrix(o.pose, o.size) };
      if (meshes[o.name]) {
        entry.kind = 'mesh';
        entry.group = buildMesh(o, meshes[o.name]);
        cell.add(entry.group);
      } else if (o.type === 'table') {
        entry.kind = 'table';
        entry.group = buildTable(o);
        entry.matrix = entry.group.matrix.clone();  // the pose; tables are drawn from their parts
        cell.add(entry.group);
      } else {
        entry.kind = 'instance';
        entry.index = k++;
        entry.color = colorOf(o);
        instanced.setMatrixAt(entry.index, entry.matrix);
        instanced.setColorAt(entry.index, entry.color);
      }
      objects.push(entry);
      byName.set(o.name, entry);
    }
    instanced.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
    instanced.frustumCulled = false;
    cell.add(instanced);
    objectLines = objectEdges(instanced, movable.length);
    cell.add(objectLines);
    zones = (sceneJson.zones || []).map(buildZone);
    for (const z of zones) cell.add(z.group);
    if (robot) scene.remove(robot.object);
    robot = robotFromGeometry(geometry);
    scene.add(robot.object);
    frame(sceneJson);
    dirty = true;
  }

  let bounds = new THREE.Box3(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
  let robotBase = new THREE.Matrix4();
  function frame(sceneJson) {
    bounds = new THREE.Box3();
    const unit = new THREE.Box3(new THREE.Vector3(-0.5, -0.5, -0.5), new THREE.Vector3(0.5, 0.5, 0.5));
    for (const e of objects) bounds.union(unit.clone().applyMatrix4(e.matrix));
    robotBase = poseToMatrix((sceneJson.robot && sceneJson.robot.base) || { xyz: [0, 0, 0] });
    const p = new THREE.Vector3().setFromMatrixPosition(robotBase);
    bounds.expandByPoint(p).expandByPoint(p.clone().add(new THREE.Vector3(0, 0, 1.8)));
    frames.setCell(bounds, robotBase);
    setTarget(guessTarget());
    setView('target');
  }

  // Before a plan: the table nothing stands on yet (where a structure will go), else the first.
  function guessTarget() {
    const tables = objects.filter((e) => e.kind === 'table');
    const free = tables.filter((t) => !objects.some((e) => e.kind === 'instance' && tableUnder([t], e.o.pose.xyz)));
    return free[0] || tables[0] || null;
  }
  function setTarget(t) {
    if (t === targetTable) return;
    targetTable = t;
    frames.setTarget(t);
    dirty = true;
  }

  function setView(name) {
    const c = bounds.getCenter(new THREE.Vector3());
    const size = bounds.getSize(new THREE.Vector3());
    const d = Math.max(size.x, size.y, size.z * 1.5, 2.5) * 0.95;
    const target = new THREE.Vector3(c.x, c.y, Math.min(c.z, 0.9));
    let pos;
    viewName = name;
    userMoved = false;
    if (name === 'target' && targetTable) {
      // Where a person stands at the target's front (its −y side, CONTRACT §2), facing its back:
      // its left is the screen's left. High enough to see over the arm and a supply table.
      const m = targetTable.matrix;
      const centre = new THREE.Vector3().setFromMatrixPosition(m);
      const top = centre.z + targetTable.o.size[2] / 2;
      const back = new THREE.Vector3(0, 1, 0).transformDirection(m).setZ(0).normalize();
      const reach = Math.max(3.0, bounds.getSize(new THREE.Vector3()).length() * 0.8);
      pos = centre.clone().addScaledVector(back, -reach).setZ(top + reach * 1.2);
      camera.position.copy(pos);
      controls.target.set(centre.x, centre.y, top);
      controls.update();
      dirty = true;
      return;
    }
    if (name === 'front') {
      pos = new THREE.Vector3(c.x, c.y - d * 1.1, target.z + d * 0.35);
    } else if (name === 'top') {
      pos = new THREE.Vector3(c.x, c.y - 0.01, target.z + d * 1.4);
    } else if (name === 'robot') {
      const base = new THREE.Vector3().setFromMatrixPosition(robotBase);
      const fwd = new THREE.Vector3(1, 0, 0).transformDirection(robotBase);
      pos = base.clone().add(fwd.clone().multiplyScalar(-1.3)).add(new THREE.Vector3(0, 0, 2.1));
      target.copy(base).add(fwd.multiplyScalar(1.2)).setZ(0.75);
    } else {
      // Three-quarter view from the front and right of the cell, high enough to see over the arm.
      pos = new THREE.Vector3(c.x + d * 0.75, c.y - d * 1.0, target.z + d * 0.8);
    }
    camera.position.copy(pos);
    controls.target.copy(target);
    controls.update();
    dirty = true;
  }

  function setPlan(p, tl) {
    plan = p;
    timeline = tl;
    if (ghost) { cell.remove(ghost); ghost.dispose(); }
    ghost = new THREE.InstancedMesh(unitBox,
      new THREE.MeshStandardMaterial({ color: 0x5aa0ff, transparent: true, opacity: 0.22, depthWrite: false }),
      Math.max(1, p.placements.length));
    ghost.count = p.placements.length;
    ghost.name = 'ghost';
    ghost.frustumCulled = false;
    ghost.visible = ghostOn;
    carry = p.placements.map((pl, i) => {
      const e = byName.get(pl.object);
      const size = e ? e.o.size : [0.1, 0.1, 0.1];
      const from = boxMatrix(pl.from, size);
      const to = boxMatrix(pl.to, size);
      ghost.setMatrixAt(i, to);
      let rel = null;
      if (robot && Number.isFinite(tl.attach[i])) {
        const tcp = robot.tcpMatrix(tl.jointsAt(tl.attach[i]));
        rel = tcp.invert().multiply(from);
      }
      return { e, from, to, rel };
    });
    ghost.instanceMatrix.needsUpdate = true;
    cell.add(ghost);
    // The target: the table under the plan's placements; the default view follows it unless the
    // camera was turned by hand.
    const tables = objects.filter((e) => e.kind === 'table');
    const under = p.placements.length ? tableUnder(tables, p.placements[0].to.xyz) : null;
    if (under && under !== targetTable) {
      setTarget(under);
      if (!userMoved && viewName === 'target') setView('target');
    }
    setTime(0);
  }

  let ghostOn = true;
  function setGhost(on) {
    ghostOn = on;
    if (ghost) ghost.visible = on;
    dirty = true;
  }

  const tmp = new THREE.Matrix4();
  function currentMatrix(e) {
    if (e.kind === 'mesh') return e.group.matrix.clone().multiply(new THREE.Matrix4().makeScale(...e.o.size));
    return e.kind === 'instance' ? (instanced.getMatrixAt(e.index, tmp), tmp.clone()) : e.matrix.clone();
  }

  function setTime(t) {
    time = t;
    if (!robot || !timeline) return;
    const q = timeline.jointsAt(t);
    robot.setJoints(q);
    const tcp = robot.tcp.matrixWorld;
    // Objects: at the pick until grasped, carried by the TCP, then at the place.
    for (const e of objects) {
      if (e.kind === 'instance') instanced.setMatrixAt(e.index, e.matrix);
      else if (e.kind === 'mesh') placeMesh(e, e.matrix);
    }
    let carrying = false;
    carry.forEach((c, i) => {
      if (!c.e || (c.e.kind !== 'instance' && c.e.kind !== 'mesh')) return;
      let m = c.from;
      if (t >= timeline.detach[i]) m = c.to;
      else if (t >= timeline.attach[i] && c.rel) { m = tmp.multiplyMatrices(tcp, c.rel); carrying = true; }
      if (c.e.kind === 'mesh') placeMesh(c.e, m);
      else instanced.setMatrixAt(c.e.index, m);
    });
    robot.setGripper(carrying, timeline.jawOpeningAt ? timeline.jawOpeningAt(t) : 0);
    instanced.instanceMatrix.needsUpdate = true;
    // The current step.
    const k = timeline.motionAt(t);
    if (k >= 0) {
      const m = plan.motions[k];
      const color = new THREE.Color(STEP_COLORS[m.step] || '#ffffff');
      marker.material.color.copy(color);
      marker.position.fromArray(m.tcp.xyz);
      marker.visible = true;
      const a = new THREE.Vector3().setFromMatrixPosition(tcp);
      lineGeom.setFromPoints([a, marker.position.clone()]);
      line.material.color.copy(color);
      line.visible = true;
      const e = byName.get(m.object);
      if (e) {
        handled.matrix.copy(currentMatrix(e));
        handled.material.color.copy(color);
        handled.visible = true;
      }
    } else {
      marker.visible = line.visible = handled.visible = false;
    }
    placeFault();
    dirty = true;
  }

  function placeFault() {
    const e = highlightName ? byName.get(highlightName) : null;
    if (!e) { fault.visible = false; return; }
    fault.matrix.copy(currentMatrix(e));
    fault.visible = true;
  }

  function highlight(name) {
    highlightName = name && byName.has(name) ? name : null;
    placeFault();
    dirty = true;
    return highlightName;
  }

  function resize() {
    const w = canvas.clientWidth || 800, h = canvas.clientHeight || 600;
    if (canvas.width !== Math.floor(w * renderer.getPixelRatio()) || canvas.height !== Math.floor(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
      dirty = true;
    }
  }
  controls.addEventListener('change', () => { dirty = true; });
  controls.addEventListener('start', () => { userMoved = true; });

  function render(force = false) {
    resize();
    if (frames.update(performance.now())) dirty = true;
    if (!dirty && !force) return false;
    renderer.render(scene, camera);
    dirty = false;
    return true;
  }

  // How much of the canvas is not background, and how many colours it shows (a blank or
  // broken WebGL canvas has ~0 and 1).
  function pixelStats() {
    render(true);
    const gl = renderer.getContext();
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const px = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    const bg = new THREE.Color(BACKGROUND);
    const [br, bgG, bb] = [bg.r * 255, bg.g * 255, bg.b * 255];
    let other = 0;
    const colours = new Set();
    for (let i = 0; i < px.length; i += 16) {  // every 4th pixel
      const r = px[i], g = px[i + 1], b = px[i + 2];
      if (Math.abs(r - br) + Math.abs(g - bgG) + Math.abs(b - bb) > 24) other++;
      colours.add((r >> 4) << 8 | (g >> 4) << 4 | (b >> 4));
    }
    return { width: w, height: h, nonBackground: other / (px.length / 16), colours: colours.size };
  }

  return {
    setCell, setPlan, setTime, setView, setGhost, highlight, render, pixelStats,
    showMove(from, to, text) { const ok = frames.showMove(new THREE.Vector3().fromArray(from), new THREE.Vector3().fromArray(to), text); dirty = true; return ok; },
    get frameLabels() { return frames.labels; },
    get moveShown() { return frames.moveShown; },
    get target() { return targetTable ? targetTable.o.name : null; },
    get view() { return viewName; },
    // Where a world point is drawn, in CSS pixels from the canvas's top left.
    screenOf(xyz) {
      camera.updateMatrixWorld();
      const v = new THREE.Vector3().fromArray(xyz).project(camera);
      return [(v.x + 1) / 2 * canvas.clientWidth, (1 - v.y) / 2 * canvas.clientHeight];
    },
    get robot() { return robot; },
    get time() { return time; },
    get highlighted() { return highlightName; },
    // Where the drawn object is now (centre, world) and where its ghost is.
    objectPosition(name) {
      const e = byName.get(name);
      return e ? new THREE.Vector3().setFromMatrixPosition(currentMatrix(e)).toArray() : null;
    },
    ghostPosition(i) {
      if (!ghost || i >= ghost.count) return null;
      ghost.getMatrixAt(i, tmp);
      return new THREE.Vector3().setFromMatrixPosition(tmp).toArray();
    },
    instanceCount() { return instanced ? instanced.count : 0; },
    // The objects drawn from their meshes: name and triangle count.
    meshes() { return objects.filter((e) => e.kind === 'mesh').map((e) => ({ name: e.o.name, triangles: e.group.geometry.index.count / 3 })); },
    // How many objects are drawn with their edges.
    edgeCount() { return objectLines ? objectLines.geometry.instanceCount : 0; },
    ghostCount() { return ghost ? ghost.count : 0; },
    // The zones drawn: name, kind, colour and opacity, and where the centre is on the canvas.
    zones() {
      return zones.map(({ z, group, style }) => ({ name: z.name, kind: z.kind, color: style.color, opacity: style.opacity,
        visible: group.visible && group.parent === cell, centre: z.pose.xyz.slice() }));
    },
    // The colour drawn at a world point [r, g, b] (0–255): what the user sees there.
    colourAt(xyz) {
      render(true);
      camera.updateMatrixWorld();
      const v = new THREE.Vector3().fromArray(xyz).project(camera);
      const gl = renderer.getContext();
      const x = Math.round((v.x + 1) / 2 * gl.drawingBufferWidth), y = Math.round((v.y + 1) / 2 * gl.drawingBufferHeight);
      const px = new Uint8Array(4);
      gl.readPixels(x, y, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      return [px[0], px[1], px[2]];
    },
    stepNames: STEPS,
  };
}
