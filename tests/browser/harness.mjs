// Shared pieces of the browser tests: Debian's Chromium through playwright-core, and the real
// `mortar studio` binary on 127.0.0.1 with an ephemeral port and its own sessions directory.
// Paths come from CTest (tests/browser/CMakeLists.txt) through the environment:
//   MORTAR_BIN         the mortar binary
//   MORTAR_SOURCE_DIR  the repository (scenes)
//   MORTAR_ARTIFACTS   where screenshots go (in the build directory)
//   MORTAR_CHROMIUM    the browser (default /usr/bin/chromium)
//   MORTAR_BROWSER_PATIENCE  how many times longer every wait may be (6 under the sanitizers)
import { spawn } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const env = {
  bin: process.env.MORTAR_BIN || '',
  source: process.env.MORTAR_SOURCE_DIR || '',
  artifacts: process.env.MORTAR_ARTIFACTS || join(tmpdir(), 'mortar-browser-artifacts'),
  chromium: process.env.MORTAR_CHROMIUM || '/usr/bin/chromium',
};

// The factor on every wait of the pages: a sanitizer build plans several times slower.
export const patience = (() => {
  const text = process.env.MORTAR_BROWSER_PATIENCE || '1';
  const n = Number(text);
  if (!Number.isFinite(n) || n < 1) throw new Error(`MORTAR_BROWSER_PATIENCE='${text}' is not a number of 1 or more.`);
  return n;
})();
// `ms` milliseconds, stretched by the patience.
export const wait = (ms) => Math.round(ms * patience);

// Fails (never skips) when something the tests need is missing.
export function requireTools() {
  const missing = [];
  if (!env.bin || !existsSync(env.bin)) missing.push(`the mortar binary (MORTAR_BIN='${env.bin}')`);
  if (!env.source || !existsSync(join(env.source, 'examples'))) missing.push(`the source tree (MORTAR_SOURCE_DIR='${env.source}')`);
  if (!existsSync(env.chromium)) missing.push(`Chromium at ${env.chromium} (install Debian's chromium: ./dev deps)`);
  if (missing.length) throw new Error('The browser tests cannot run without ' + missing.join(', ') + '.');
  mkdirSync(env.artifacts, { recursive: true });
}

export async function launchBrowser() {
  let chromium;
  try {
    ({ chromium } = await import('playwright-core'));
  } catch (e) {
    throw new Error('playwright-core is not installed in tests/browser: run ./dev deps (npm ci in tests/browser).');
  }
  return chromium.launch({
    executablePath: env.chromium,
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    // playwright starts the browser with a new, empty profile (its own --user-data-dir) every time.
  });
}

// Starts `mortar studio` and resolves when it prints its URL.
export function startStudio(scene, sessionsDir) {
  const dir = sessionsDir || mkdtempSync(join(tmpdir(), 'mortar-studio-sessions-'));
  const proc = spawn(env.bin, ['studio', '--scene', scene, '--port', '0', '--sessions', dir], { stdio: ['ignore', 'pipe', 'pipe'] });
  let out = '', err = '';
  proc.stderr.on('data', (d) => { err += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`mortar studio did not print its URL in ${wait(20000) / 1000} s: ` + err)), wait(20000));
    proc.stdout.on('data', (d) => {
      out += d;
      const m = /open (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: m[1], dir, proc, stderr: () => err,
          stop: () => new Promise((r) => { if (proc.exitCode !== null) return r(proc.exitCode); proc.once('exit', (c) => r(c)); proc.kill('SIGTERM'); }),
          cleanup: () => rmSync(dir, { recursive: true, force: true }),
        });
      }
    });
    proc.once('exit', (code) => { clearTimeout(timer); reject(new Error(`mortar studio exited with ${code}: ${err}`)); });
  });
}

export async function newPage(browser) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  page.setDefaultTimeout(wait(30000));
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.stack || e.message));
  page.errors = errors;
  return page;
}

// Types an instruction and waits until its turn is in the conversation.
export async function say(page, text) {
  const before = await page.evaluate(() => window.mortarStudio.state.turns);
  await page.fill('#say-input', text);
  await page.press('#say-input', 'Enter');
  await page.waitForFunction((n) => window.mortarStudio.state.turns > n && !window.mortarStudio.state.busy, before, { timeout: wait(60000) });
  return page.evaluate(() => { const t = window.mortarStudio.session.turns; return t[t.length - 1]; });
}

export async function startNewSession(page, url) {
  await page.goto(url);
  await page.waitForSelector('#btn-new', { state: 'visible' });
  await page.click('#btn-new');
  await page.waitForFunction(() => window.mortarStudio && window.mortarStudio.state.id);
}

export const shot = (page, name) => page.screenshot({ path: join(env.artifacts, name) });
