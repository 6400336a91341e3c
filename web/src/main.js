// The mortar studio page: the conversation, the 3D preview of the plan and its animation.
// Served by `mortar studio` (live, over the JSON API) or inlined in a `mortar plan --preview`
// file (read-only, from window.MORTAR_PREVIEW).
import * as THREE from 'three';
import { api } from './api.js';
import { buildTimeline, STEPS } from './timeline.js';
import { createViewer, STEP_COLORS } from './viewer.js';

const $ = (id) => document.getElementById(id);
const el = (tag, props = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(props)) {
    if (k === 'dataset') Object.assign(e.dataset, v);
    else if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
};
const fmt = (x) => x.toFixed(2);
const plural = (n, word) => `${n} ${word}${n === 1 ? '' : 's'}`;
// Seconds as a person reads them: "42.0 s", "12 min 5 s", "5 h 48 min".
function duration(s) {
  if (s < 600) return `${s.toFixed(1)} s`;
  const m = Math.floor(s / 60);
  if (m < 60) return `${m} min ${Math.floor(s - m * 60)} s`;
  return `${Math.floor(m / 60)} h ${m % 60} min`;
}
// The primitives that start a structure (not those that refine one): the header names the turn
// that started the plan shown.
const BUILDS = new Set(['WALL', 'GRID', 'LINEAR', 'STACK', 'PLACE']);

const state = {
  preview: !!window.MORTAR_PREVIEW,
  id: null,
  session: null,
  robotGeometry: null,
  timeline: null,
  playing: false,
  ended: false,
  speed: 1,
  time: 0,
  busy: false,
  currentMotion: -1,
  sceneKey: '',
};

const viewer = createViewer($('view'));

// ---- conversation ------------------------------------------------------------------------

function setBusy(b, why = '') {
  state.busy = b;
  document.body.dataset.busy = String(b);
  for (const id of ['say-input', 'say-send', 'btn-undo', 'btn-approve']) $(id).disabled = b;
  if (!b) updateButtons();
  $('status-line').textContent = b ? why : '';
}

function updateButtons() {
  const s = state.session;
  const hasPlan = !!(s && s.plan.placements.length);
  $('btn-undo').disabled = state.busy || !s || s.undo_depth === 0;
  $('btn-approve').disabled = state.busy || !hasPlan || s.approved;
  const badge = $('approval');
  badge.dataset.approved = String(!!(s && s.approved));
  badge.textContent = s && s.approved ? 'approved ✓' : 'not approved';
  const canExport = !state.busy && !!(s && s.approved && hasPlan);
  $('btn-export').disabled = !canExport;
  $('btn-export').title = canExport ? 'Check the program (preflight), then download it' : 'Approve the plan first; then check and download its robot program';
  if (!canExport) $('export-panel').hidden = true;
}

// ---- export --------------------------------------------------------------------------------

function setFormats(formats) {
  const sel = $('export-format');
  sel.replaceChildren(...(formats || []).map((f) => el('option', { value: f }, f)));
}

// The preflight first: its findings are shown, and only a plan that passes offers the download.
async function checkExport() {
  if (!state.id || state.busy) return;
  const format = $('export-format').value;
  const r = await api.preflight(state.id, format);
  const panel = $('export-panel');
  panel.hidden = false;
  const verdict = $('export-verdict');
  const list = $('export-findings');
  list.replaceChildren();
  if (!r.ok) {
    verdict.dataset.ok = 'false';
    verdict.textContent = r.error.message;
    $('btn-download').hidden = true;
    return;
  }
  const p = r.data;
  for (const f of p.findings) list.append(el('li', { dataset: { severity: f.severity } }, `${f.severity}: ${f.message}`));
  verdict.dataset.ok = String(p.ok);
  verdict.textContent = p.ok
    ? `The ${p.format} program passed the preflight${p.findings.length ? ' with the notes below' : ''}.`
    : (p.approved ? `The ${p.format} program cannot be written; the preflight found:` : 'Approve the plan first.');
  const btn = $('btn-download');
  btn.hidden = !p.ok;
  btn.dataset.format = p.format;
  btn.textContent = p.download ? `Download ${p.download}` : 'Download';
  if (p.ok) btn.focus();
}

async function downloadProgram() {
  const r = await api.exportProgram(state.id, $('btn-download').dataset.format);
  if (!r.ok) {
    $('export-verdict').dataset.ok = 'false';
    $('export-verdict').textContent = r.error.message;
    return;
  }
  const a = el('a', { href: URL.createObjectURL(r.blob), download: r.name });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 10000);
}

function renderTurns() {
  const list = $('turns');
  list.replaceChildren();
  const turns = state.session ? state.session.turns : [];
  for (const t of turns) {
    const answer = el('div', { class: 'answer', dataset: { status: t.status } }, t.message);
    if (t.subject) answer.append(' ', el('span', { class: 'subject' }, `(highlighted: ${t.subject})`));
    list.append(el('li', { dataset: { turn: String(t.turn), status: t.status } }, el('div', { class: 'said' }, t.said), answer));
  }
  if (state.error) {
    list.append(el('li', { dataset: { status: 'error' } }, el('div', { class: 'answer', dataset: { status: 'error' } }, state.error)));
  }
  list.scrollTop = list.scrollHeight;
  // Choices of a clarification question, as buttons (only for the latest turn).
  const box = $('choices');
  box.replaceChildren();
  const last = turns[turns.length - 1];
  if (last && last.status === 'needs_clarification' && Array.isArray(last.choices) && !state.preview) {
    for (const c of last.choices) {
      box.append(el('button', { type: 'button', class: 'choice', dataset: { choice: c }, onclick: () => say(c) }, c));
    }
  }
  // The object at fault in the latest turn, highlighted in 3D.
  const subject = last && last.status !== 'ok' && last.subject ? last.subject : null;
  const shown = viewer.highlight(subject);
  const note = $('highlight-note');
  note.hidden = !shown;
  note.textContent = shown ? `${shown}: ${last.message}` : '';
}

function renderSession() {
  const s = state.session;
  $('session-title').textContent = titleOf(s);
  $('scene-name').textContent = s ? s.scene.name : '';
  // The cell is rebuilt only when the scene is another one.
  const key = JSON.stringify(s.scene);
  if (key !== state.sceneKey && state.robotGeometry) {
    viewer.setCell(s.scene, state.robotGeometry, state.meshes || {});
    state.sceneKey = key;
  }
  renderTurns();
  renderPlan();
  updateButtons();
}

function titleOf(s) {
  if (!s || !s.turns.length) return 'New session';
  if (!s.plan.placements.length) return s.turns[0].said;
  let title = s.turns[0].said;
  for (const t of s.turns) {
    const ops = Array.isArray(t.primitives) ? t.primitives.map((p) => p && p.op) : [];
    if (t.status === 'ok' && ops.some((op) => BUILDS.has(op))) title = t.said;
  }
  return title;
}

// After a turn the cursor stays in the input, so the next refinement is typed straight away.
function keepTyping() {
  if (!state.preview && $('start').hidden) $('say-input').focus();
}

async function say(text) {
  if (!text.trim() || state.busy || !state.id) return;
  setBusy(true, 'Planning…');
  const r = await api.say(state.id, text);
  // From the answer to the first frame that shows it (read back by the scale test).
  state.pendingTiming = { answer: performance.now(), bytes: r.bytes || 0 };
  state.error = r.ok ? null : r.error.message;
  if (r.ok) {
    state.session = r.data.session;
    if (r.data.saved === false) state.error = r.data.warning;
  }
  setBusy(false);
  renderSession();
  keepTyping();
}

async function undo() {
  if (state.busy || !state.id) return;
  setBusy(true, 'Undoing…');
  const r = await api.undo(state.id);
  state.error = r.ok ? null : r.error.message;
  if (r.ok) state.session = r.data.session;
  setBusy(false);
  renderSession();
  keepTyping();
}

async function approve() {
  if (state.busy || !state.id) return;
  setBusy(true, 'Approving…');
  const r = await api.approve(state.id);
  state.error = r.ok ? null : r.error.message;
  if (r.ok) state.session = r.data.session;
  setBusy(false);
  renderSession();
}

// ---- plan and animation --------------------------------------------------------------------

// Words for a refinement's move: "15 cm left (Table_2's frame)" from the turn's MOVE.
function moveWords(turn, target) {
  const prims = turn && Array.isArray(turn.primitives) ? turn.primitives : [];
  const m = prims.find((p) => p && p.op === 'MOVE');
  if (!m) return '';
  const cm = Math.round((m.magnitude_m || 0) * 1000) / 10;
  const where = m.direction || (m.toward ? `toward ${m.toward}` : m.away_from ? `away from ${m.away_from}` : 'moved');
  const frame = m.frame || target;
  return `${cm} cm ${where}${frame ? ` (${frame === 'robot' ? 'the robot' : frame}'s frame)` : ''}`;
}

// When the same objects are placed elsewhere, their centre's move is shown as an arrow for a moment.
function showRefinement(before, plan) {
  if (!before || !plan.placements.length) return;
  const was = new Map(before.map((p) => [p.object, p.to.xyz]));
  const a = [0, 0, 0], b = [0, 0, 0];
  let n = 0;
  for (const p of plan.placements) {
    const q = was.get(p.object);
    if (!q) continue;
    for (let i = 0; i < 3; ++i) { a[i] += q[i]; b[i] += p.to.xyz[i]; }
    ++n;
  }
  if (n === 0 || n !== plan.placements.length) return;
  const from = a.map((x) => x / n), to = b.map((x) => x / n);
  if (Math.hypot(to[0] - from[0], to[1] - from[1], to[2] - from[2]) < 0.005) return;
  const turns = state.session.turns;
  viewer.showMove(from, to, moveWords(turns[turns.length - 1], viewer.target) || 'moved');
}

let lastPlanKey = '';
let lastPlacements = null;
function renderPlan() {
  const plan = state.session.plan;
  const key = JSON.stringify([plan.placements, plan.motions.length, !!plan.trajectory]);
  if (key === lastPlanKey) return;
  lastPlanKey = key;
  const before = lastPlacements;
  lastPlacements = plan.placements;
  state.timeline = buildTimeline(plan, state.robotGeometry);
  viewer.setPlan(plan, state.timeline);
  state.playing = false;
  state.ended = false;
  state.currentMotion = -2;  // the footer's label is made again for the new plan
  setTime(0);
  showRefinement(before, plan);
  // Counts read back by people and tests.
  const n = plan.placements.length;
  const types = new Map();
  const byName = new Map(state.session.scene.objects.map((o) => [o.name, o]));
  for (const p of plan.placements) {
    const o = byName.get(p.object);
    const t = o ? o.type : 'object';
    types.set(t, (types.get(t) || 0) + 1);
  }
  const words = [...types].map(([t, c]) => `${c} ${t}${c === 1 ? '' : 's'}`).join(', ');
  $('stat-objects').dataset.count = String(n);
  $('stat-objects').textContent = n ? words : 'no plan yet';
  $('stat-motions').dataset.count = String(plan.motions.length);
  $('stat-motions').textContent = n ? `${plan.motions.length} motions` : '';
  renderMotionList(plan);
  updatePlayer();
}

// ---- the motion list: one row per placement with its six-step cycle ---------------------
// A long plan draws only the rows in sight (and a few around them): a 1,000-brick plan would
// otherwise build 8,000 nodes. Rows then have one fixed height.
const ROW_HEIGHT = 46;     // [px] a placement row in a long list
const VIRTUAL_FROM = 60;   // placements from which the list draws only what is in sight
const motionList = { plan: null, virtual: false, first: -1, last: -1 };

function placementRow(plan, i) {
  const p = plan.placements[i];
  const cycle = el('div', { class: 'cycle' });
  for (let k = i * 6; k < Math.min(i * 6 + 6, plan.motions.length); ++k) {
    const m = plan.motions[k];
    cycle.append(el('span', {
      class: 'motion-chip', title: `${m.step} (${m.gripper}) at (${m.tcp.xyz.map(fmt).join(', ')}) m`,
      style: `background:${STEP_COLORS[m.step] || '#666'}`, dataset: { motion: String(k), step: m.step },
      onclick: () => { pause(); setTime(state.timeline.timeOfMotion(k)); },
    }, m.step));
  }
  const to = p.to.xyz.map(fmt).join(', ');
  return el('li', { class: 'placement', dataset: { object: p.object, index: String(i) } },
    el('span', { class: 'what' }, `${i + 1}. ${p.object} → (${to}) m`), cycle);
}

function renderMotionList(plan) {
  const list = $('motion-list');
  motionList.plan = plan;
  motionList.virtual = plan.placements.length >= VIRTUAL_FROM;
  motionList.first = motionList.last = -1;
  list.dataset.virtual = String(motionList.virtual);
  list.style.paddingTop = list.style.paddingBottom = '';
  list.replaceChildren();
  if (motionList.virtual) {
    list.scrollTop = 0;
    drawRows();
    return;
  }
  const frag = document.createDocumentFragment();
  for (let i = 0; i < plan.placements.length; ++i) frag.append(placementRow(plan, i));
  list.append(frag);
}

function drawRows() {
  if (!motionList.virtual) return;
  const list = $('motion-list');
  const n = motionList.plan.placements.length;
  const view = list.clientHeight || 400;
  const first = Math.max(0, Math.floor(list.scrollTop / ROW_HEIGHT) - 4);
  const last = Math.min(n, Math.ceil((list.scrollTop + view) / ROW_HEIGHT) + 4);
  if (first === motionList.first && last === motionList.last) return;
  motionList.first = first;
  motionList.last = last;
  list.style.paddingTop = `${first * ROW_HEIGHT}px`;
  list.style.paddingBottom = `${(n - last) * ROW_HEIGHT}px`;
  const frag = document.createDocumentFragment();
  for (let i = first; i < last; ++i) frag.append(placementRow(motionList.plan, i));
  list.replaceChildren(frag);
  markCurrent(false);
}
$('motion-list').addEventListener('scroll', () => requestAnimationFrame(drawRows));

// The current step's chip, highlighted and (when `reveal`) scrolled into sight.
function markCurrent(reveal) {
  const list = $('motion-list');
  const k = state.currentMotion;
  const old = list.querySelector('.motion-chip.current');
  if (old && old.dataset.motion !== String(k)) old.classList.remove('current');
  if (k < 0) return;
  if (reveal && motionList.virtual) {
    const top = Math.floor(k / 6) * ROW_HEIGHT;
    if (top < list.scrollTop || top + ROW_HEIGHT > list.scrollTop + list.clientHeight) {
      list.scrollTop = Math.max(0, top - list.clientHeight / 3);
      drawRows();
    }
  }
  const chip = list.querySelector(`.motion-chip[data-motion="${k}"]`);
  if (!chip) return;
  chip.classList.add('current');
  if (reveal && !motionList.virtual) chip.scrollIntoView({ block: 'nearest' });
}

function setTime(t) {
  const tl = state.timeline;
  if (!tl) return;
  state.time = Math.min(Math.max(0, t), tl.duration);
  viewer.setTime(state.time);
  const k = tl.motionAt(state.time);
  if (k !== state.currentMotion) {
    state.currentMotion = k;
    markCurrent(true);
    const m = k >= 0 ? state.session.plan.motions[k] : null;
    $('current-step').textContent = m
      ? `step ${(k % 6) + 1}/6: ${m.step} ${m.object} (motion ${k + 1} of ${state.session.plan.motions.length})`
      : state.time >= tl.duration && tl.duration > 0 ? 'done: back at home' : '';
  }
  updatePlayer();
}

function updatePlayer() {
  const tl = state.timeline;
  const d = tl ? tl.duration : 0;
  $('scrub').value = d > 0 ? String(Math.round((state.time / d) * 1000)) : '0';
  $('time').textContent = d < 600 ? `${state.time.toFixed(1)} / ${d.toFixed(1)} s` : `${duration(state.time)} / ${duration(d)}`;
  const btn = $('btn-play');
  btn.textContent = state.playing ? 'Pause' : 'Play';
  btn.dataset.state = state.playing ? 'playing' : state.ended ? 'ended' : 'paused';
  btn.disabled = d === 0;
}

function play() {
  if (!state.timeline || state.timeline.duration === 0) return;
  if (state.time >= state.timeline.duration) setTime(0);
  state.playing = true;
  state.ended = false;
  updatePlayer();
}
function pause() {
  state.playing = false;
  updatePlayer();
}

let last = performance.now();
function tick(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  if (state.playing && state.timeline) {
    const t = state.time + dt * state.speed;
    if (t >= state.timeline.duration) {
      state.playing = false;
      state.ended = true;
      setTime(state.timeline.duration);
    } else {
      setTime(t);
    }
  }
  if (viewer.render() && state.pendingTiming) {
    const p = state.pendingTiming;
    state.lastTiming = { answerToFrameMs: performance.now() - p.answer, responseBytes: p.bytes };
    state.pendingTiming = null;
  }
  requestAnimationFrame(tick);
}

// ---- sessions ------------------------------------------------------------------------------

function closeStart() {
  if ($('start').hidden) return;
  $('start').hidden = true;
  keepTyping();
}

async function showStart() {
  $('start').hidden = false;
  $('btn-close-start').hidden = !state.id;  // nothing to go back to before a session is open
  (state.id ? $('btn-close-start') : $('btn-new')).focus();
  const [sc, list] = await Promise.all([api.scene(), api.sessions()]);
  if (sc.ok) $('start-scene').textContent = `Scene: ${sc.data.name} — ${sc.data.objects.length} objects.`;
  const ul = $('session-list');
  ul.replaceChildren();
  if (!list.ok || !list.data.sessions.length) {
    ul.append(el('li', { class: 'muted' }, list.ok ? 'none yet' : list.error.message));
    return;
  }
  for (const s of list.data.sessions) {
    ul.append(el('li', { dataset: { id: s.id }, onclick: () => openSession(s.id) },
      el('div', {}, s.title),
      el('div', { class: 'muted' }, `${s.scene} · ${plural(s.turns, 'turn')} · ${s.placements === null ? 'resumed when opened' : plural(s.placements, 'placement')}` +
        `${s.approved ? ' · approved' : ''} · ${s.updated}`)));
  }
}

async function openSession(id) {
  // A saved session is resumed on the server when first opened (its turns replayed): say so.
  if (!$('start').hidden) $('start-scene').textContent = 'Opening the session (a saved one replays its turns; a long plan takes a few seconds)…';
  const [r, g, m] = await Promise.all([api.open(id), api.robot(id), api.meshes(id)]);
  if (!r.ok || !g.ok || !m.ok) {
    state.error = (!r.ok ? r : !g.ok ? g : m).error.message;
    await showStart();
    $('start-scene').textContent = state.error;
    return;
  }
  state.id = id;
  state.session = r.data.session;
  state.robotGeometry = g.data;
  state.meshes = m.data;
  setFormats(g.data.export_formats);
  state.sceneKey = '';
  lastPlanKey = '';
  lastPlacements = null;
  state.error = null;
  if (location.hash !== `#/session/${id}`) history.replaceState(null, '', `#/session/${id}`);
  $('start').hidden = true;
  renderSession();
  $('say-input').focus();
}

async function newSession() {
  const r = await api.create();
  if (!r.ok) {
    $('start-scene').textContent = r.error.message;
    return;
  }
  await openSession(r.data.id);
}

// ---- wiring --------------------------------------------------------------------------------

$('say-form').addEventListener('submit', (ev) => {
  ev.preventDefault();
  const text = $('say-input').value;
  $('say-input').value = '';
  say(text);
});
$('btn-undo').addEventListener('click', undo);
$('btn-approve').addEventListener('click', approve);
$('btn-sessions').addEventListener('click', showStart);
$('btn-new').addEventListener('click', newSession);
$('btn-close-start').addEventListener('click', closeStart);
$('btn-export').addEventListener('click', checkExport);
$('btn-download').addEventListener('click', downloadProgram);
$('btn-export-close').addEventListener('click', () => { $('export-panel').hidden = true; keepTyping(); });
$('export-format').addEventListener('change', () => { if (!$('export-panel').hidden) checkExport(); });
document.addEventListener('keydown', (ev) => { if (ev.key === 'Escape' && state.id) closeStart(); });
$('start').addEventListener('click', (ev) => { if (ev.target === $('start') && state.id) closeStart(); });
$('btn-play').addEventListener('click', () => (state.playing ? pause() : play()));
$('scrub').addEventListener('input', (ev) => {
  pause();
  if (state.timeline) setTime((Number(ev.target.value) / 1000) * state.timeline.duration);
});
$('speed').addEventListener('change', (ev) => { state.speed = Number(ev.target.value); });
$('ghost-toggle').addEventListener('change', (ev) => viewer.setGhost(ev.target.checked));
for (const b of document.querySelectorAll('#camera-presets button')) b.addEventListener('click', () => viewer.setView(b.dataset.view));
const legend = $('step-legend');
STEPS.forEach((s, i) => legend.append(el('span', { class: 'motion-chip', style: `background:${STEP_COLORS[s]}` }, `${i + 1} ${s}`)));

// What tests (and curious people, in the console) can read back.
window.mortarStudio = {
  get state() { return { id: state.id, time: state.time, duration: state.timeline ? state.timeline.duration : 0,
    playing: state.playing, ended: state.ended, busy: state.busy, currentMotion: state.currentMotion,
    highlighted: viewer.highlighted, turns: state.session ? state.session.turns.length : 0,
    fromTrajectory: state.timeline ? state.timeline.fromTrajectory : false, lastTiming: state.lastTiming || null } },
  get session() { return state.session; },
  // The robot drawn: the scene's, as the server described it.
  get robot() {
    const r = viewer.robot;
    return r ? { model: state.robotGeometry.model, title: r.title, home: r.home.slice(), joints: r.jointsDeg.slice() } : null;
  },
  viewer,
  setSpeed(x) { state.speed = x; },
  // Shows a session view as it is (read-only use: previews, performance checks).
  show(session) { state.session = session; state.sceneKey = ''; lastPlanKey = ''; renderSession(); },
  // Average milliseconds to pose and draw one frame at `frames` times spread over the plan.
  frameCost(frames = 60) {
    const d = state.timeline ? state.timeline.duration : 0;
    const t0 = performance.now();
    for (let i = 0; i < frames; ++i) { setTime((d * i) / frames); viewer.render(true); }
    viewer.pixelStats();  // waits for the GPU to finish
    return (performance.now() - t0) / frames;
  },
  play, pause, setTime,
  jointsAt: (t) => state.timeline.jointsAt(t),
  pixelStats: () => viewer.pixelStats(),
  // Largest distance between the drawn arm's TCP and each motion's TCP [m]: the page's
  // kinematics agree with mortar's.
  fkError() {
    const r = viewer.robot;
    let worst = 0;
    for (const m of state.session.plan.motions) {
      const p = new THREE.Vector3().setFromMatrixPosition(r.tcpMatrix(m.joints_deg));
      worst = Math.max(worst, p.distanceTo(new THREE.Vector3().fromArray(m.tcp.xyz)));
    }
    return worst;
  },
  // Largest difference [deg] between the animation at the moment it reaches each motion and that
  // motion's joints: the played trajectory passes through every keyframe.
  // [deg] how far the animation is from the keyframes where the arm stops (the via points it
  // passes through a blend, which the server checked, are not stood at).
  keyframeError() {
    const tl = state.timeline;
    let worst = 0;
    state.session.plan.motions.forEach((m, k) => {
      if (tl.blendOfMotion(k) > 0) return;
      const q = tl.jointsAt(tl.timeOfMotion(k));
      for (let i = 0; i < 6; ++i) worst = Math.max(worst, Math.abs(q[i] - m.joints_deg[i]));
    });
    return worst;
  },
};

async function start() {
  requestAnimationFrame(tick);
  if (state.preview) {
    document.body.dataset.preview = 'true';
    const p = window.MORTAR_PREVIEW;
    state.session = p.session;
    state.robotGeometry = p.robot;
    state.meshes = p.meshes || {};
    $('topbar').querySelector('.brand').append(' · preview');
    renderSession();
    return;
  }
  const m = /^#\/session\/([A-Za-z0-9_-]+)$/.exec(location.hash);
  if (m) await openSession(m[1]);
  else await showStart();
}
start();
