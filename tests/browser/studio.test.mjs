// The studio in a real browser: Debian's Chromium (headless, playwright-core) against the real
// `mortar studio` binary on loopback. The paper's conversation on the brick-wall scene (9 bricks,
// 54 motions, animation to the end, refine, undo, approve), a clarification with its choice
// buttons, an infeasible turn with its object highlighted, a session that survives a restart of
// the server, and the offline preview file. The reference: the server's own plan JSON, read
// through the page. Screenshots go to MORTAR_ARTIFACTS; the WebGL canvas is checked not blank.
// Cost: one browser and one tab serve every test (a page load in SwiftShader costs seconds), and
// the tests that can share one studio and one planned wall do, as named subtests.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';
import { env, launchBrowser, newPage, requireTools, say, shot, startNewSession, startStudio, wait } from './harness.mjs';

const PAPER = 'Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.';
let browser;
let tab;  // the one tab: each test loads its studio into it (or opens a new session in it)

before(async () => {
  requireTools();
  browser = await launchBrowser();
  tab = await newPage(browser);
});
after(async () => { if (browser) await browser.close(); });

// The tab for the next test: the errors of the one before forgotten, the default viewport back.
async function freshTab() {
  tab.errors.length = 0;
  await tab.unrouteAll();
  await tab.setViewportSize({ width: 1400, height: 860 });
  return tab;
}

// A test's own studio on `scene`, loaded into the tab with a new session; stopped after `body`.
async function withStudio(scene, body) {
  const studio = await startStudio(join(env.source, scene));
  const page = await freshTab();
  try {
    await startNewSession(page, studio.url);
    await body(page, studio);
  } finally {
    await studio.stop();
    studio.cleanup();
  }
}

function assertCanvasNotBlank(stats, what) {
  assert.ok(stats.width > 200 && stats.height > 200, `${what}: the canvas is ${stats.width}×${stats.height}`);
  assert.ok(stats.nonBackground > 0.05, `${what}: only ${(stats.nonBackground * 100).toFixed(1)} % of the canvas is not background`);
  assert.ok(stats.colours > 10, `${what}: the canvas shows only ${stats.colours} colours`);
}

const near = (a, b, tol = 1e-6) => a.every((x, i) => Math.abs(x - b[i]) <= tol);

test('the paper conversation: plan, animate, refine, undo, approve, resume', async () => {
  await withStudio('examples/scenes/brick_wall.json', async (page, studio) => {
    const t1 = await say(page, PAPER);
    assert.equal(t1.status, 'ok', t1.message);
    // What the page shows: 9 bricks and 54 motions, in the stats and in the motion list.
    assert.equal(await page.getAttribute('#stat-objects', 'data-count'), '9');
    assert.match(await page.textContent('#stat-objects'), /^9 bricks$/);
    assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54');
    assert.match(await page.textContent('#stat-motions'), /^54 motions$/);
    assert.equal(await page.locator('#motion-list .motion-chip').count(), 54);
    assert.equal(await page.locator('#motion-list .placement').count(), 9);
    const steps = await page.locator('#motion-list .placement').first().locator('.motion-chip').allTextContents();
    assert.deepEqual(steps, ['approach', 'descend', 'grasp', 'lift', 'transfer', 'release']);
    assert.equal(await page.evaluate(() => window.mortarStudio.viewer.ghostCount()), 9);
    // The drawn arm's kinematics agree with mortar's: every motion's TCP within 1 µm.
    assert.ok(await page.evaluate(() => window.mortarStudio.fkError()) < 1e-6);
    // The page plays the server's timed, collision-checked trajectory, and it passes through every
    // keyframe motion; the bricks are drawn with their edges.
    const plan = await page.evaluate(() => window.mortarStudio.session.plan);
    assert.ok(plan.trajectory && plan.trajectory.form === 'segments' && plan.trajectory.segments.length > 50, 'the plan view carries a trajectory');
    // The page samples the compact trajectory where mortar samples its own: `mortar plan --json`'s
    // samples every 20 ms, each within 0.05° of the page's.
    const cliPlan = JSON.parse(execFileSync(env.bin, ['plan', '--scene', join(env.source, 'examples/scenes/brick_wall.json'), '--say', PAPER, '--json', '--trajectory', '--quiet'], { maxBuffer: 1 << 28 }).toString());
    const cliTrajectory = cliPlan.trajectory || (cliPlan.plan && cliPlan.plan.trajectory);
    assert.ok(cliTrajectory && cliTrajectory.samples.length > 100, 'mortar plan --json keeps its samples');
    const sampleErr = await page.evaluate((samples) => {
      let worst = 0;
      for (const s of samples) {
        const q = window.mortarStudio.jointsAt(s.t);
        for (let i = 0; i < 6; ++i) worst = Math.max(worst, Math.abs(q[i] - s.joints_deg[i]));
      }
      return worst;
    }, cliTrajectory.samples);
    assert.ok(sampleErr < 0.05, `the page's trajectory is ${sampleErr}° from mortar's samples`);
    assert.equal(await page.evaluate(() => window.mortarStudio.state.fromTrajectory), true);
    assert.ok(Math.abs(await page.evaluate(() => window.mortarStudio.state.duration) - plan.trajectory.duration_s) < 1e-9);
    const keyErr = await page.evaluate(() => window.mortarStudio.keyframeError());
    assert.ok(keyErr < 0.05, `the animation misses a keyframe by ${keyErr}°`);
    assert.equal(await page.evaluate(() => window.mortarStudio.viewer.edgeCount()), 9);

    // Play to the end, fast.
    await page.selectOption('#speed', '100');
    await page.click('#btn-play');
    await page.waitForFunction(() => window.mortarStudio.state.playing, null, { timeout: wait(5000) });
    // Partway, the current step is highlighted in the list.
    await page.waitForSelector('.motion-chip.current', { timeout: wait(10000) });
    await page.waitForFunction(() => window.mortarStudio.state.ended, null, { timeout: wait(60000) });
    const end = await page.evaluate(() => window.mortarStudio.state);
    assert.ok(end.duration > 10 && Math.abs(end.time - end.duration) < 1e-9, JSON.stringify(end));
    assert.equal(await page.getAttribute('#btn-play', 'data-state'), 'ended');
    // Every brick stands where the plan puts it.
    const placed = await page.evaluate(() => window.mortarStudio.session.plan.placements.map(
      (p) => ({ to: p.to.xyz, at: window.mortarStudio.viewer.objectPosition(p.object) })));
    for (const p of placed) assert.ok(near(p.at, p.to, 1e-6), JSON.stringify(p));
    await page.waitForTimeout(200);
    assertCanvasNotBlank(await page.evaluate(() => window.mortarStudio.pixelStats()), 'the built wall');
    await shot(page, 'studio_wall.png');
    if (process.env.MORTAR_DOCS_SCREENSHOT) copyFileSync(join(env.artifacts, 'studio_wall.png'), process.env.MORTAR_DOCS_SCREENSHOT);

    // Refine: the wall moves 10 cm backward (−y of Table_2), in the plan and in the 3D ghost.
    const ghostBefore = await page.evaluate(() => [...Array(9).keys()].map((i) => window.mortarStudio.viewer.ghostPosition(i)));
    const t2 = await say(page, 'Move the wall 10cm backward');
    assert.equal(t2.status, 'ok', t2.message);
    const ghostAfter = await page.evaluate(() => [...Array(9).keys()].map((i) => window.mortarStudio.viewer.ghostPosition(i)));
    for (let i = 0; i < 9; ++i) {
      assert.ok(Math.abs(ghostAfter[i][1] - (ghostBefore[i][1] - 0.1)) < 1e-6, `brick ${i}: y ${ghostBefore[i][1]} → ${ghostAfter[i][1]}`);
      assert.ok(Math.abs(ghostAfter[i][0] - ghostBefore[i][0]) < 1e-6 && Math.abs(ghostAfter[i][2] - ghostBefore[i][2]) < 1e-6);
    }
    assert.match(await page.textContent('#motion-list .placement .what'), /1\.15, 0\.78/);
    await shot(page, 'studio_moved.png');

    // Undo: back where it was.
    const before = await page.evaluate(() => window.mortarStudio.state.turns);
    await page.click('#btn-undo');
    await page.waitForFunction((n) => window.mortarStudio.state.turns > n && !window.mortarStudio.state.busy, before);
    const ghostUndone = await page.evaluate(() => [...Array(9).keys()].map((i) => window.mortarStudio.viewer.ghostPosition(i)));
    for (let i = 0; i < 9; ++i) assert.ok(near(ghostUndone[i], ghostBefore[i]), `brick ${i} after undo`);

    // Approve.
    assert.equal(await page.getAttribute('#approval', 'data-approved'), 'false');
    await page.click('#btn-approve');
    await page.waitForSelector('#approval[data-approved="true"]');
    assert.equal(await page.isDisabled('#btn-approve'), true);
    assert.deepEqual(page.errors, []);

    // Restart the server: the session is listed and resumes exactly (turns, plan, approval).
    const id = await page.evaluate(() => window.mortarStudio.state.id);
    const session = await page.evaluate(() => window.mortarStudio.session);
    assert.equal(await studio.stop(), 0);
    const again = await startStudio(join(env.source, 'examples/scenes/brick_wall.json'), studio.dir);
    try {
      await page.goto(again.url);
      await page.waitForSelector(`#session-list li[data-id="${id}"]`);
      await page.click(`#session-list li[data-id="${id}"]`);
      await page.waitForFunction((i) => window.mortarStudio.state.id === i, id);
      const resumed = await page.evaluate(() => window.mortarStudio.session);
      assert.deepEqual(resumed.turns, session.turns);
      assert.deepEqual(resumed.plan, session.plan);
      assert.equal(resumed.approved, true);
      assert.equal(await page.locator('#turns > li').count(), 3);
    } finally {
      await again.stop();
    }
  });
});

// The studio draws and animates whichever robot the scene names: the ABB and UR example scenes,
// each arm built from the server's description (its own joints, home and speeds), its drawn TCP
// at every motion's, the animation through every keyframe and back to its own home.
for (const [file, model] of [['brick_wall_abb.json', 'abb_irb4600_60_205'], ['brick_wall_ur10e.json', 'ur10e']]) {
  test(`the studio draws and animates the ${model} of ${file}`, async () => {
    await withStudio(`examples/scenes/${file}`, async (page) => {
      const robot = await page.evaluate(() => window.mortarStudio.robot);
      assert.equal(robot.model, model);
      assert.ok(near(robot.joints, robot.home), 'the arm starts at its home');
      // The export control offers the formats this robot takes: its controller's language first.
      assert.deepEqual(await page.locator('#export-format option').allTextContents(),
        [model.startsWith('abb') ? 'rapid' : 'urscript', 'json', 'csv']);
      const t1 = await say(page, PAPER);
      assert.equal(t1.status, 'ok', t1.message);
      assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54');
      assert.equal(await page.evaluate(() => window.mortarStudio.session.plan.robot.model), model);
      assert.ok(await page.evaluate(() => window.mortarStudio.fkError()) < 1e-6, 'the drawn TCP is at every motion');
      const keyErr = await page.evaluate(() => window.mortarStudio.keyframeError());
      assert.ok(keyErr < 0.05, `the animation misses a keyframe by ${keyErr}°`);
      const d = await page.evaluate(() => window.mortarStudio.state.duration);
      await page.evaluate((t) => window.mortarStudio.setTime(t), d / 3);
      const mid = await page.evaluate(() => window.mortarStudio.robot);
      assert.ok(!near(mid.joints, mid.home, 1), 'partway the arm is away from home');
      await page.evaluate((t) => window.mortarStudio.setTime(t), d);
      const end = await page.evaluate(() => window.mortarStudio.robot);
      assert.ok(near(end.joints, end.home, 1e-6), `the plan ends at home: ${end.joints}`);
      await page.waitForTimeout(200);
      assertCanvasNotBlank(await page.evaluate(() => window.mortarStudio.pixelStats()), `the ${model} wall`);
      await shot(page, `studio_${model}.png`);
      assert.deepEqual(page.errors, []);
    });
  });
}

// The scene's zones (docs/SCENE.md): the keep-out cabinet drawn red and the reduced-speed walkway
// amber, both translucent, each tinting the canvas where it stands; the wall is still built
// (over the cabinet, not through it).
test('the studio draws keep-out and reduced-speed zones', async () => {
  await withStudio('examples/scenes/brick_wall_zones.json', async (page, studio) => {
    const zones = await page.evaluate(() => window.mortarStudio.viewer.zones());
    assert.deepEqual(zones.map((z) => [z.name, z.kind, z.color]),
      [['cabinet', 'keep_out', '#dc2626'], ['walkway', 'reduced_speed', '#f59e0b']]);
    for (const z of zones) assert.ok(z.visible && z.opacity > 0 && z.opacity < 1, JSON.stringify(z));
    await page.evaluate(() => window.mortarStudio.viewer.setView('iso'));
    // What is drawn at each zone's centre leans to its colour: red over green and blue for the
    // cabinet; red and green over blue (amber) for the walkway.
    const [r1, g1, b1] = await page.evaluate((c) => window.mortarStudio.viewer.colourAt(c), zones[0].centre);
    assert.ok(r1 > g1 + 30 && r1 > b1 + 30, `the keep-out zone is drawn ${[r1, g1, b1]}`);
    const [r2, g2, b2] = await page.evaluate((c) => window.mortarStudio.viewer.colourAt(c), zones[1].centre);
    assert.ok(r2 > b2 + 30 && g2 > b2 + 10, `the reduced-speed zone is drawn ${[r2, g2, b2]}`);
    const t1 = await say(page, PAPER);
    assert.equal(t1.status, 'ok', t1.message);
    assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54');
    assertCanvasNotBlank(await page.evaluate(() => window.mortarStudio.pixelStats()), 'the wall with zones');
    await shot(page, 'studio_zones.png');
    assert.deepEqual(page.errors, []);
  });
});

// An object that names a mesh (docs/SCENE.md): an L-shaped bracket the test writes as an ASCII
// STL beside a copy of the brick-wall scene, drawn from its 24 triangles in its colour; where the
// L is cut away the floor shows, although its box covers that corner.
function writeBracketScene() {
  const dir = mkdtempSync(join(tmpdir(), 'mortar-mesh-scene-'));
  mkdirSync(join(dir, 'parts'));
  const boxes = [[[0, 0, 0], [0.6, 0.2, 0.3]], [[0, 0.2, 0], [0.2, 0.6, 0.3]]];
  const faces = [[0, 2, 1], [1, 2, 3], [4, 5, 6], [5, 7, 6], [0, 1, 4], [1, 5, 4], [2, 6, 3], [3, 6, 7], [0, 4, 2], [2, 4, 6], [1, 3, 5], [3, 7, 5]];
  let stl = 'solid bracket\n';
  for (const [lo, hi] of boxes) {
    const corner = (c) => [c & 1 ? hi[0] : lo[0], c & 2 ? hi[1] : lo[1], c & 4 ? hi[2] : lo[2]];
    for (const f of faces) stl += ` facet normal 0 0 0\n  outer loop\n${f.map((c) => `   vertex ${corner(c).join(' ')}\n`).join('')}  endloop\n endfacet\n`;
  }
  writeFileSync(join(dir, 'parts', 'bracket.stl'), stl + 'endsolid bracket\n');
  const scene = JSON.parse(readFileSync(join(env.source, 'examples/scenes/brick_wall.json'), 'utf8'));
  scene.objects.push({ name: 'bracket', type: 'fixture', size: [0.6, 0.6, 0.3], color: 'blue',
    pose: { xyz: [1.3, -0.2, 0.15], rpy_deg: [0, 0, 0] }, mesh: 'parts/bracket.stl' });
  writeFileSync(join(dir, 'scene.json'), JSON.stringify(scene));
  return dir;
}

test('an object that names a mesh is drawn from its triangles', async () => {
  const dir = writeBracketScene();
  const studio = await startStudio(join(dir, 'scene.json'));
  const page = await freshTab();
  try {
    await startNewSession(page, studio.url);
    assert.deepEqual(await page.evaluate(() => window.mortarStudio.viewer.meshes()), [{ name: 'bracket', triangles: 24 }]);
    await page.evaluate(() => window.mortarStudio.viewer.setView('iso'));
    // On the L's long arm (its box's −y half): blue. In the cut-away corner (+x, +y): not blue.
    const [r1, g1, b1] = await page.evaluate(() => window.mortarStudio.viewer.colourAt([1.3, -0.4, 0.3]));
    assert.ok(b1 > r1 + 30 && b1 > g1 + 10, `the bracket's arm is drawn ${[r1, g1, b1]}`);
    const [r2, g2, b2] = await page.evaluate(() => window.mortarStudio.viewer.colourAt([1.5, 0.0, 0.3]));
    assert.ok(!(b2 > r2 + 30 && b2 > g2 + 10), `the cut-away corner of the bracket is drawn ${[r2, g2, b2]}, as if it were its box`);
    await shot(page, 'studio_mesh.png');
    assert.deepEqual(page.errors, []);
  } finally {
    await studio.stop();
    studio.cleanup();
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a clarification question offers its choices as buttons', async () => {
  await withStudio('tests/data/studio_three_tables.json', async (page, studio) => {
    const t = await say(page, 'put the bricks on the table');
    assert.equal(t.status, 'needs_clarification', t.message);
    assert.ok(Array.isArray(t.choices) && t.choices.length >= 2, JSON.stringify(t));
    const buttons = await page.locator('#choices button').allTextContents();
    assert.deepEqual(buttons, t.choices);
    assert.match(await page.textContent('#turns > li:last-child .answer'), /\?/);
    await shot(page, 'studio_clarification.png');
    // A click answers with that choice.
    const n = await page.evaluate(() => window.mortarStudio.state.turns);
    await page.click(`#choices button[data-choice="${t.choices[0]}"]`);
    await page.waitForFunction((k) => window.mortarStudio.state.turns > k && !window.mortarStudio.state.busy, n, { timeout: wait(60000) });
    const answered = await page.evaluate(() => { const ts = window.mortarStudio.session.turns; return ts[ts.length - 1]; });
    assert.equal(answered.said, t.choices[0]);
    assert.deepEqual(page.errors, []);
  });
});

// On the planned wall (orientation() planned it): the plan stays as it was.
async function infeasibleTurn(page) {
  assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54', 'the wall is planned');
  const t = await say(page, 'move the wall 2 m to the left');
  assert.equal(t.status, 'infeasible', t.message);
  assert.ok(t.subject, 'the turn names the object at fault: ' + JSON.stringify(t));
  assert.equal(await page.evaluate(() => window.mortarStudio.state.highlighted), t.subject);
  assert.equal(await page.isVisible('#highlight-note'), true);
  assert.match(await page.textContent('#highlight-note'), new RegExp(t.subject));
  assert.match(await page.textContent('#turns > li:last-child .answer'), new RegExp(`highlighted: ${t.subject}`));
  // The plan is unchanged: still 9 bricks and 54 motions.
  assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54');
  await page.evaluate(() => window.mortarStudio.setTime(1e9));
  await page.waitForTimeout(200);
  assertCanvasNotBlank(await page.evaluate(() => window.mortarStudio.pixelStats()), 'the highlighted object');
  await shot(page, 'studio_infeasible.png');
  assert.deepEqual(page.errors, []);
}

test('mortar plan --preview writes one HTML file that shows the plan offline', async () => {
  const out = join(mkdtempSync(join(tmpdir(), 'mortar-preview-')), 'wall.html');
  execFileSync(env.bin, ['plan', '--scene', join(env.source, 'examples/scenes/brick_wall.json'), '--say', PAPER,
    '--quiet', '--preview', out], { stdio: 'pipe' });
  assert.ok(existsSync(out) && statSync(out).size > 100000);
  const page = await freshTab();
  try {
    // Offline: every request other than the file itself is refused.
    const requests = [];
    await page.route('**/*', (route) => {
      const u = route.request().url();
      if (u.startsWith('file:') || u.startsWith('data:')) return route.continue();
      requests.push(u);
      return route.abort();
    });
    await page.goto(pathToFileURL(out).href);
    await page.waitForFunction(() => window.mortarStudio && window.mortarStudio.session);
    assert.equal(await page.getAttribute('#stat-objects', 'data-count'), '9');
    assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54');
    assert.equal(await page.isVisible('#say-form'), false);
    await page.evaluate(() => window.mortarStudio.setTime(1e9));
    await page.waitForTimeout(200);
    assertCanvasNotBlank(await page.evaluate(() => window.mortarStudio.pixelStats()), 'the preview');
    await shot(page, 'preview.png');
    assert.deepEqual(requests, []);
    assert.deepEqual(page.errors, []);
  } finally {
    await page.unrouteAll();
  }
});

// Rectangles of the controls that must all be seen and usable; every pair is checked apart.
async function controlRects(page) {
  return page.evaluate(() => {
    const sel = '#view-bars button, #view-bars label, #stats span, #topbar > *, #player > *, #say-form > *, #conversation .row > *';
    return [...document.querySelectorAll(sel)]
      .filter((e) => !e.classList.contains('sr-only') && getComputedStyle(e).visibility !== 'hidden')
      .map((e) => { const r = e.getBoundingClientRect(); return { id: e.id || e.textContent.trim().slice(0, 20), x: r.x, y: r.y, w: r.width, h: r.height }; })
      .filter((r) => r.w > 0 && r.h > 0);
  });
}
function assertApart(rects, what) {
  const overlap = (a, b) => a.x + 0.5 < b.x + b.w && b.x + 0.5 < a.x + a.w && a.y + 0.5 < b.y + b.h && b.y + 0.5 < a.y + a.h;
  for (let i = 0; i < rects.length; ++i) {
    for (let j = i + 1; j < rects.length; ++j) {
      assert.ok(!overlap(rects[i], rects[j]), `${what}: '${rects[i].id}' and '${rects[j].id}' overlap: ${JSON.stringify([rects[i], rects[j]])}`);
    }
  }
}

// In a new session opened from the sessions dialog, in the same tab (no reload).
async function keyboardFlow(page) {
  const old = await page.evaluate(() => window.mortarStudio.state.id);
  await page.click('#btn-sessions');
  await page.waitForSelector('#btn-new', { state: 'visible' });
  await page.click('#btn-new');
  await page.waitForFunction((o) => window.mortarStudio.state.id && window.mortarStudio.state.id !== o, old);
  assert.equal(await page.evaluate(() => window.mortarStudio.state.turns), 0, 'the new session is empty');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'say-input');
  assert.equal(await page.locator('label[for="say-input"]').count(), 1);
  assert.equal(await page.getAttribute('#turns', 'aria-live'), 'polite');
  // The cursor stays in the input after every turn: three turns typed without a click.
  assert.equal((await say(page, 'Pick a brick from Table 1 and put it on Table 2')).status, 'ok');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'say-input');
  assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '6');
  assert.equal((await say(page, PAPER)).status, 'ok');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'say-input');
  const motions = Number(await page.getAttribute('#stat-motions', 'data-count'));
  assert.ok(motions > 6);
  assert.match(await page.textContent('#current-step'), new RegExp(`\\(motion 1 of ${motions}\\)`));
  assert.match(await page.textContent('#session-title'), /stack them as a wall/);
  // The footer follows a plan change even when the motion index stays the same.
  const u = await say(page, 'undo');
  assert.equal(u.status, 'ok', u.message);
  assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '6');
  assert.match(await page.textContent('#current-step'), /\(motion 1 of 6\)/);
  assert.equal(await page.evaluate(() => document.activeElement.id), 'say-input');
  // The conversation panel has room: at least 300 px at 1280×720.
  await page.setViewportSize({ width: 1280, height: 720 });
  const turnsHeight = await page.evaluate(() => document.getElementById('turns').getBoundingClientRect().height);
  assert.ok(turnsHeight >= 300, `the conversation is ${turnsHeight} px high`);
  // The sessions dialog closes with Esc and with its button; the list says "1 placement".
  await page.click('#btn-sessions');
  await page.waitForSelector('#start', { state: 'visible' });
  const id = await page.evaluate(() => window.mortarStudio.state.id);
  await page.waitForSelector(`#session-list li[data-id="${id}"]`);
  assert.match(await page.textContent(`#session-list li[data-id="${id}"]`), /· 1 placement ·/);
  await page.keyboard.press('Escape');
  await page.waitForSelector('#start', { state: 'hidden' });
  assert.equal(await page.evaluate(() => document.activeElement.id), 'say-input');
  await page.click('#btn-sessions');
  await page.waitForSelector('#start', { state: 'visible' });
  await page.click('#btn-close-start');
  await page.waitForSelector('#start', { state: 'hidden' });
  // From 800 px wide to a tablet held landscape: no control covers another, the ghost toggle is
  // where a click reaches it.
  for (const [w, h] of [[800, 600], [1024, 768], [1180, 820], [1920, 1080]]) {
    await page.setViewportSize({ width: w, height: h });
    await page.waitForTimeout(100);
    const rects = await controlRects(page);
    assert.ok(rects.length > 15, JSON.stringify(rects));
    assertApart(rects, `${w}×${h}`);
    for (const r of rects) assert.ok(r.x >= 0 && r.x + r.w <= w + 0.5 && r.y + r.h <= h + 0.5, `${w}×${h}: '${r.id}' is off the screen: ${JSON.stringify(r)}`);
    const hit = await page.evaluate(() => {
      const r = document.getElementById('ghost-toggle').getBoundingClientRect();
      const e = document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2);
      return e && (e.id === 'ghost-toggle' || e.id === 'ghost-label');
    });
    assert.ok(hit, `${w}×${h}: the ghost toggle is covered`);
    if (w === 800) await shot(page, 'studio_800.png');
  }
  assert.deepEqual(page.errors, []);
}

// The files of a stored ZIP archive (what the studio sends): name → bytes.
function unzipStored(buf) {
  const files = new Map();
  let at = 0;
  while (buf.readUInt32LE(at) === 0x04034b50) {
    assert.equal(buf.readUInt16LE(at + 8), 0, 'entries are stored');
    const size = buf.readUInt32LE(at + 18);
    const nameLen = buf.readUInt16LE(at + 26), extra = buf.readUInt16LE(at + 28);
    const name = buf.subarray(at + 30, at + 30 + nameLen).toString('utf8');
    const start = at + 30 + nameLen + extra;
    files.set(name, buf.subarray(start, start + size));
    at = start + size;
  }
  assert.equal(buf.readUInt32LE(at), 0x02014b50, 'the central directory follows the entries');
  return files;
}

// On the planned wall, not approved yet.
async function exportFromThePage(page, studio) {
  assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '54', 'the wall is planned');
  const id = await page.evaluate(() => window.mortarStudio.state.id);
  const formats = await page.locator('#export-format option').allTextContents();
  assert.deepEqual(formats, ['krl', 'json', 'csv']);
  // Before approval: no export control to press, and the API refuses in words.
  assert.equal(await page.isDisabled('#btn-export'), true);
  const refused = await page.evaluate(async (i) => {
    const r = await fetch(`/api/sessions/${i}/export?format=krl`);
    return { status: r.status, body: await r.json() };
  }, id);
  assert.equal(refused.status, 409);
  assert.equal(refused.body.error.type, 'conflict');
  assert.match(refused.body.error.message, /not been approved/);
  await page.click('#btn-approve');
  await page.waitForSelector('#approval[data-approved="true"]');
  // Each format: the preflight's findings in the page, then the download.
  const cli = mkdtempSync(join(tmpdir(), 'mortar-export-'));
  for (const format of ['krl', 'json']) {
    await page.selectOption('#export-format', format);
    await page.click('#btn-export');
    await page.waitForSelector('#export-panel', { state: 'visible' });
    await page.waitForSelector('#btn-download:not([hidden])');
    assert.equal(await page.getAttribute('#export-verdict', 'data-ok'), 'true');
    const pf = await page.evaluate(async ({ i, f }) => (await fetch(`/api/sessions/${i}/preflight?format=${f}`)).json(), { i: id, f: format });
    assert.equal(await page.locator('#export-findings li').count(), pf.findings.length);
    if (format === 'krl') await shot(page, 'studio_export.png');
    const [download] = await Promise.all([page.waitForEvent('download'), page.click('#btn-download')]);
    const got = readFileSync(await download.path());
    // What `mortar export --session FILE --format F` writes, byte for byte.
    const out = join(cli, format);
    execFileSync(env.bin, ['export', '--session', join(studio.dir, `${id}.json`), '--format', format, '--out', out], { stdio: 'pipe' });
    const written = readdirSync(out).sort();
    if (format === 'krl') {
      assert.match(download.suggestedFilename(), /\.zip$/);
      const files = unzipStored(got);
      assert.deepEqual([...files.keys()].sort(), written);
      for (const f of written) assert.ok(files.get(f).equals(readFileSync(join(out, f))), `${f} differs from mortar export's`);
    } else {
      assert.deepEqual([download.suggestedFilename()], written);
      assert.ok(got.equals(readFileSync(join(out, written[0]))), `${written[0]} differs from mortar export's`);
    }
  }
  assert.deepEqual(page.errors, []);
}

async function orientation(page) {
  assert.equal(await page.evaluate(() => window.mortarStudio.viewer.view), 'target');
  assert.equal((await say(page, PAPER)).status, 'ok');
  assert.equal(await page.evaluate(() => window.mortarStudio.viewer.target), 'Table_2');
  // The frame words: the target's edges, the compass and the robot's forward, each drawn where
  // it belongs on the screen (left of right, front below back).
  const labels = await page.evaluate(() => window.mortarStudio.viewer.frameLabels.map((l) => ({ ...l, screen: window.mortarStudio.viewer.screenOf(l.position) })));
  const at = (text) => { const l = labels.find((x) => x.text === text); assert.ok(l, `no '${text}' label: ${JSON.stringify(labels)}`); return l.screen; };
  assert.ok(at('left')[0] < at('right')[0] - 50, `left ${at('left')} and right ${at('right')}`);
  assert.ok(at('front')[1] > at('back')[1] + 10, `front ${at('front')} is not below back ${at('back')}`);
  at('N');
  at('robot forward');
  const centre = () => page.evaluate(() => {
    const v = window.mortarStudio.viewer;
    const n = v.ghostCount();
    const c = [0, 0, 0];
    for (let i = 0; i < n; ++i) v.ghostPosition(i).forEach((x, k) => { c[k] += x / n; });
    return { world: c, screen: v.screenOf(c) };
  });
  const before = await centre();
  const t = await say(page, 'move the wall 15 cm to the left');
  assert.equal(t.status, 'ok', t.message);
  const after = await centre();
  assert.ok(Math.abs(after.world[0] - (before.world[0] - 0.15)) < 1e-6, `world x ${before.world[0]} → ${after.world[0]}`);
  assert.ok(after.screen[0] < before.screen[0] - 10, `the wall went from screen x ${before.screen[0].toFixed(1)} to ${after.screen[0].toFixed(1)}: not to the left`);
  assert.equal(await page.evaluate(() => window.mortarStudio.viewer.moveShown), true, 'the move is shown as an arrow');
  await page.waitForTimeout(150);
  await shot(page, 'studio_orientation.png');
  assert.deepEqual(page.errors, []);
}

// The tests that need only the brick-wall scene share one studio and one tab: the wall planned
// once serves the orientation, the infeasible turn and the export, in that order; the keyboard
// flow then starts a new session from the sessions dialog. Each reports by its own name.
test('one studio on the brick-wall scene', async (t) => {
  await withStudio('examples/scenes/brick_wall.json', async (page, studio) => {
    await t.test('orientation: the default camera stands at the target\'s front; a move to the left goes left on the screen', () => orientation(page));
    await t.test('an infeasible turn is explained and its object highlighted in 3D', () => infeasibleTurn(page));
    await t.test('export from the page: refused before approval, preflight shown, bytes as mortar export writes them', () => exportFromThePage(page, studio));
    await t.test('the keyboard flow, the sessions dialog, the footer after a plan change, 800 px and a tablet', () => keyboardFlow(page));
  });
});
