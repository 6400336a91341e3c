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
  $('session-title').textContent = s && s.turns.length ? s.turns[0].said : 'New session';
  $('scene-name').textContent = s ? s.scene.name : '';
  // The cell is rebuilt only when the scene is another one.
  const key = JSON.stringify(s.scene);
  if (key !== state.sceneKey && state.robotGeometry) {
    viewer.setCell(s.scene, state.robotGeometry);
    state.sceneKey = key;
  }
  renderTurns();
  renderPlan();
  updateButtons();
}

async function say(text) {
  if (!text.trim() || state.busy || !state.id) return;
  setBusy(true, 'Planning…');
  const r = await api.say(state.id, text);
  state.error = r.ok ? null : r.error.message;
  if (r.ok) {
    state.session = r.data.session;
    if (r.data.saved === false) state.error = r.data.warning;
  }
  setBusy(false);
  renderSession();
}

async function undo() {
  if (state.busy || !state.id) return;
  setBusy(true, 'Undoing…');
  const r = await api.undo(state.id);
  state.error = r.ok ? null : r.error.message;
  if (r.ok) state.session = r.data.session;
  setBusy(false);
  renderSession();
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

let lastPlanKey = '';
function renderPlan() {
  const plan = state.session.plan;
  const key = JSON.stringify([plan.placements, plan.motions.length, !!plan.trajectory]);
  if (key === lastPlanKey) return;
  lastPlanKey = key;
  state.timeline = buildTimeline(plan, state.robotGeometry);
  viewer.setPlan(plan, state.timeline);
  state.playing = false;
  state.ended = false;
  setTime(0);
  // Counts read back by people and tests.
  const n = plan.placements.length;
  const types = new Map();
  for (const p of plan.placements) {
    const o = state.session.scene.objects.find((x) => x.name === p.object);
    const t = o ? o.type : 'object';
    types.set(t, (types.get(t) || 0) + 1);
  }
  const words = [...types].map(([t, c]) => `${c} ${t}${c === 1 ? '' : 's'}`).join(', ');
  $('stat-objects').dataset.count = String(n);
  $('stat-objects').textContent = n ? words : 'no plan yet';
  $('stat-motions').dataset.count = String(plan.motions.length);
  $('stat-motions').textContent = n ? `${plan.motions.length} motions` : '';
  // The motion list: one row per placement with its six-step cycle.
  const list = $('motion-list');
  list.replaceChildren();
  const frag = document.createDocumentFragment();
  plan.placements.forEach((p, i) => {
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
    frag.append(el('li', { class: 'placement', dataset: { object: p.object, index: String(i) } },
      el('span', { class: 'what' }, `${i + 1}. ${p.object} → (${to}) m`), cycle));
  });
  list.append(frag);
  updatePlayer();
}

function setTime(t) {
  const tl = state.timeline;
  if (!tl) return;
  state.time = Math.min(Math.max(0, t), tl.duration);
  viewer.setTime(state.time);
  const k = tl.motionAt(state.time);
  if (k !== state.currentMotion) {
    const old = document.querySelector('.motion-chip.current');
    if (old) old.classList.remove('current');
    state.currentMotion = k;
    if (k >= 0) {
      const chip = document.querySelector(`.motion-chip[data-motion="${k}"]`);
      if (chip) {
        chip.classList.add('current');
        chip.scrollIntoView({ block: 'nearest' });
      }
    }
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
  $('time').textContent = `${state.time.toFixed(1)} / ${d.toFixed(1)} s`;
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
  viewer.render();
  requestAnimationFrame(tick);
}

// ---- sessions ------------------------------------------------------------------------------

async function showStart() {
  $('start').hidden = false;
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
      el('div', { class: 'muted' }, `${s.scene} · ${s.turns} turn${s.turns === 1 ? '' : 's'} · ${s.placements} placements` +
        `${s.approved ? ' · approved' : ''} · ${s.updated}`)));
  }
}

async function openSession(id) {
  const [r, g] = await Promise.all([api.open(id), api.robot(id)]);
  if (!r.ok || !g.ok) {
    state.error = (r.ok ? g : r).error.message;
    await showStart();
    $('start-scene').textContent = state.error;
    return;
  }
  state.id = id;
  state.session = r.data.session;
  state.robotGeometry = g.data;
  state.sceneKey = '';
  lastPlanKey = '';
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
    fromTrajectory: state.timeline ? state.timeline.fromTrajectory : false } },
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
  keyframeError() {
    const tl = state.timeline;
    let worst = 0;
    state.session.plan.motions.forEach((m, k) => {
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
    $('topbar').querySelector('.brand').append(' · preview');
    renderSession();
    return;
  }
  const m = /^#\/session\/([A-Za-z0-9_-]+)$/.exec(location.hash);
  if (m) await openSession(m[1]);
  else await showStart();
}
start();
