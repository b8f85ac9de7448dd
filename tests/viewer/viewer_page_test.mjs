// The replay page in a real browser: Debian's Chromium, headless, software WebGL, no network.
// It records a side kick with `skillforge run --record`, writes the page with `skillforge view`,
// opens it and checks what a user sees: the robot is drawn, the picture changes between two
// frames, and the controls (play/pause, speed, scrub bar, camera orbit) respond.
//
//   node viewer_page_test.mjs SKILLFORGE_EXE SOURCE_DIR WORK_DIR VIEWER_DIR [CHROMIUM]
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join } from 'node:path';
import { pathToFileURL } from 'node:url';

const [exe, source, work, viewerDir, chromiumPath = '/usr/bin/chromium'] = process.argv.slice(2);
if (!existsSync(chromiumPath)) {
  console.log(`FAIL no Chromium at ${chromiumPath}: run scripts/install-deps.sh (Debian's chromium package)`);
  process.exit(1);
}
const { chromium } = createRequire(join(viewerDir, 'package.json'))('playwright-core');

rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
const replay = join(work, 'side_kick.replay.json');
const page_file = join(work, 'side_kick.replay.html');
execFileSync(exe, ['run', join(source, 'configs/kicks/side_kick_left.cfg'), '--record', replay], { stdio: 'pipe' });
execFileSync(exe, ['view', replay], { stdio: 'pipe' });

// What a closed network needs: no sandbox as root, software GL, and nothing that phones home.
const browser = await chromium.launch({
  executablePath: chromiumPath,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
    '--disable-background-networking', '--disable-component-update', '--disable-default-apps', '--disable-sync',
    '--no-first-run', '--no-default-browser-check', '--metrics-recording-only', '--disable-features=Translate,MediaRouter,OptimizationHints',
    '--host-resolver-rules=MAP * ~NOTFOUND'],
});
let failed = false;
const check = async (name, body) => {
  try {
    await body();
    console.log(`ok   ${name}`);
  } catch (e) {
    failed = true;
    console.log(`FAIL ${name}: ${e.message}`);
  }
};
try {
  const page = await browser.newPage({ viewport: { width: 900, height: 700 } });
  const errors = [], requests = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('request', (r) => { if (!/^(file|data|blob):/.test(r.url())) requests.push(r.url()); });
  await page.goto(pathToFileURL(page_file).href);
  await page.waitForFunction(() => window.SkillForgeViewer?.views?.length === 1, null, { timeout: 30000 });

  // Pixel statistics of the WebGL canvas: how many pixels have the robot's blue, and a hash.
  const pixels = () => page.evaluate(() => {
    const canvas = document.querySelector('section.replay canvas');
    const copy = document.createElement('canvas');
    copy.width = canvas.width;
    copy.height = canvas.height;
    const g = copy.getContext('2d');
    g.drawImage(canvas, 0, 0);
    const d = g.getImageData(0, 0, copy.width, copy.height).data;
    let robot = 0, hash = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4) {
      const [r, gr, b] = [d[i], d[i + 1], d[i + 2]];
      if (b > r + 60 && b > gr + 30) ++robot;
      if (i % 64 === 0) colours.add((r << 16) | (gr << 8) | b);
      hash = (hash * 31 + r * 7 + gr * 3 + b) | 0;
    }
    return { robot, colours: colours.size, hash, size: copy.width * copy.height };
  });
  const time = () => page.locator('.time').textContent();
  const scrub = page.locator('.scrub');

  await check('the page needs no network and has no errors', async () => {
    assert.deepEqual(requests, []);
    assert.deepEqual(errors, []);
  });
  let first;
  await check('it draws the field and the robot (a canvas that is not blank)', async () => {
    first = await pixels();
    assert.ok(first.size > 100000, `canvas of ${first.size} pixels`);
    assert.ok(first.colours > 20, `only ${first.colours} colours: blank`);
    assert.ok(first.robot > 0.005 * first.size, `robot pixels: ${first.robot} of ${first.size}`);
  });
  await check('the scrub bar moves the replay, and the picture changes between two frames', async () => {
    await scrub.focus();
    await page.keyboard.press('Home');
    const t0 = await time(), p0 = await pixels();
    for (let k = 0; k < 80; ++k) await page.keyboard.press('ArrowRight');  // 1.6 s: the kicking leg is up
    const t1 = await time(), p1 = await pixels();
    assert.notEqual(t1, t0);
    assert.match(t1, /^1\.[0-9]{2} s/);
    assert.notEqual(p1.hash, p0.hash, 'the same picture at two frames');
    assert.ok(p1.robot > 0.005 * p1.size, 'the robot is still in the picture');
  });
  await check('play and pause', async () => {
    await page.keyboard.press('Home');
    const before = await time();
    await page.locator('.play').click();
    assert.equal(await page.locator('.play').textContent(), 'Pause');
    await page.waitForFunction((t) => document.querySelector('.time').textContent !== t, before, { timeout: 10000 });
    await page.locator('.play').click();
    assert.equal(await page.locator('.play').textContent(), 'Play');
    const paused = await time();
    await page.waitForTimeout(400);
    assert.equal(await time(), paused, 'it moved on while paused');
  });
  await check('speed: 4x plays faster than real time', async () => {
    await scrub.focus();
    await page.keyboard.press('Home');
    await page.locator('.speed').selectOption('4');
    const start = Date.now();
    await page.locator('.play').click();
    await page.waitForTimeout(700);
    await page.locator('.play').click();
    const wall = (Date.now() - start) / 1000;
    const played = parseFloat(await time());
    assert.ok(played > 1.5 * wall, `played ${played} s of replay in ${wall} s at 4x`);
  });
  await check('dragging the mouse orbits the camera (same frame, another picture)', async () => {
    const t = await time(), before = await pixels();
    const box = await page.locator('section.replay canvas').boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 150, box.y + box.height / 2 + 30, { steps: 8 });
    await page.mouse.up();
    const after = await pixels();
    assert.equal(await time(), t);
    assert.notEqual(after.hash, before.hash, 'the picture did not change');
  });
  await check('still no errors and no network', async () => {
    assert.deepEqual(requests, []);
    assert.deepEqual(errors, []);
  });
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
