// The studio at scale: a generated scene of 1,000 bricks (100 piles of 10 into a 25-course wall),
// said in words, in Chromium against the real binary. Asserted: the answer is under 5 MB, the
// page shows all 1,000 bricks and 6,000 motions while drawing only the step rows in sight, the
// long duration reads in hours and minutes, and a restarted studio lists the saved session at once
// and resumes it when opened. Reported (BENCHMARKS.md; never asserted): the answer's size, the time
// from the answer to the first frame that shows it, the page's memory, the restart's times.
import assert from 'node:assert/strict';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { env, launchBrowser, newPage, requireTools, say, shot, startNewSession, startStudio, wait } from './harness.mjs';
import { THOUSAND_SAY, writeThousandBrickScene } from './thousand_bricks.mjs';

let browser;
before(async () => {
  requireTools();
  browser = await launchBrowser();
});
after(async () => { if (browser) await browser.close(); });

test('a 1,000-brick plan: under 5 MB, drawn from its answer, the step list drawn where it is seen', async () => {
  const scene = writeThousandBrickScene(join(mkdtempSync(join(tmpdir(), 'mortar-thousand-')), 'thousand_bricks.json'));
  const studio = await startStudio(scene);
  const page = await newPage(browser);
  const figures = {};
  try {
    await startNewSession(page, studio.url);
    const t0 = Date.now();
    const turn = await say(page, THOUSAND_SAY);
    figures.say_to_seen_s = (Date.now() - t0) / 1000;
    assert.equal(turn.status, 'ok', turn.message);
    await page.waitForFunction(() => window.mortarStudio.state.lastTiming, null, { timeout: wait(60000) });
    const timing = await page.evaluate(() => window.mortarStudio.state.lastTiming);
    figures.response_bytes = timing.responseBytes;
    figures.answer_to_first_frame_ms = Math.round(timing.answerToFrameMs);
    assert.ok(timing.responseBytes > 100000 && timing.responseBytes < 5e6, `the answer is ${timing.responseBytes} bytes`);
    // The plan's own answer (GET …/plan) is small too.
    const planBytes = await page.evaluate(async (id) => (await (await fetch(`/api/sessions/${id}/plan`)).arrayBuffer()).byteLength,
      await page.evaluate(() => window.mortarStudio.state.id));
    figures.plan_bytes = planBytes;
    assert.ok(planBytes < 5e6, `GET …/plan is ${planBytes} bytes`);
    assert.equal(await page.getAttribute('#stat-objects', 'data-count'), '1000');
    assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '6000');
    assert.equal(await page.evaluate(() => window.mortarStudio.viewer.ghostCount()), 1000);
    // The step list: every row reachable, few drawn.
    assert.equal(await page.getAttribute('#motion-list', 'data-virtual'), 'true');
    const nodes = await page.evaluate(() => document.getElementById('motion-list').getElementsByTagName('*').length);
    figures.step_list_nodes = nodes;
    assert.ok(nodes < 600, `the step list holds ${nodes} nodes`);
    await page.evaluate(() => { const l = document.getElementById('motion-list'); l.scrollTop = l.scrollHeight; });
    await page.waitForSelector('#motion-list .placement[data-index="999"]');
    // Jumping to a late motion highlights its chip, scrolled into sight.
    await page.evaluate(() => window.mortarStudio.setTime(window.mortarStudio.state.duration * 0.5));
    const k = await page.evaluate(() => window.mortarStudio.state.currentMotion);
    assert.ok(k > 2000, `motion ${k}`);
    await page.waitForSelector(`#motion-list .motion-chip.current[data-motion="${k}"]`);
    // Hours read as hours.
    assert.match(await page.textContent('#time'), /\d+ h \d+ min$/);
    const d = await page.evaluate(() => window.mortarStudio.state.duration);
    figures.plan_duration_h = Math.round((d / 3600) * 100) / 100;
    assert.ok(await page.evaluate(() => window.mortarStudio.keyframeError()) < 0.05);
    figures.page_heap_mb = await page.evaluate(() => (performance.memory ? Math.round(performance.memory.usedJSHeapSize / 1e6) : null));
    // Five frames: each costs most of a second in SwiftShader, and the figure is only reported.
    figures.frame_ms = Math.round((await page.evaluate(() => window.mortarStudio.frameCost(5))) * 10) / 10;
    await page.evaluate(() => window.mortarStudio.setTime(1e9));
    await page.waitForTimeout(200);
    await shot(page, 'studio_thousand.png');
    assert.deepEqual(page.errors, []);

    // A restart with that session saved: listening at once, the session listed, resumed when opened.
    const id = await page.evaluate(() => window.mortarStudio.state.id);
    assert.equal(await studio.stop(), 0);
    const r0 = Date.now();
    const again = await startStudio(scene, studio.dir);
    figures.restart_to_listen_s = (Date.now() - r0) / 1000;
    try {
      await page.goto(again.url);
      await page.waitForSelector(`#session-list li[data-id="${id}"]`);
      assert.match(await page.textContent(`#session-list li[data-id="${id}"]`), /resumed when opened/);
      const o0 = Date.now();
      await page.click(`#session-list li[data-id="${id}"]`);
      await page.waitForFunction((i) => window.mortarStudio.state.id === i, id, { timeout: wait(120000) });
      figures.resume_on_open_s = (Date.now() - o0) / 1000;
      assert.equal(await page.getAttribute('#stat-motions', 'data-count'), '6000');
      assert.match(again.stderr(), /resumed session .* \(1 turn, 1000 placements\) in [\d.]+ s/);
    } finally {
      await again.stop();
    }
  } finally {
    console.log(`# 1,000-brick studio figures: ${JSON.stringify(figures)}`);
    writeFileSync(join(env.artifacts, 'thousand_bricks_figures.json'), JSON.stringify(figures, null, 1) + '\n');
    await page.close();
    await studio.stop();
    studio.cleanup();
  }
});
