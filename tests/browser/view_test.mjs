// The `study view` page in a real browser: Debian's chromium, headless, driven by
// playwright-core. Writes a page of two 15 s runs of the flat gait cmaes_flat_coupled_many, opens it from disk
// with the network cut off, checks what the page reports, moves the time scrubber with the
// mouse and the keyboard and compares the torso the page shows with `study replay --record`'s, and checks two
// screenshots of the 3-D scene alone (cropped between the panel and the controls, kept in OUT_DIR)
// are neither blank nor equal, so the panel and the scrubber cannot pass them over an empty scene.
//
// usage: node view_test.mjs STUDY_BIN SOURCE_DIR OUT_DIR      exit 0 pass, 1 fail, 77 skip
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const CHROMIUM = '/usr/bin/chromium';
const [studyBin, sourceDir, outDir] = process.argv.slice(2);
if (!outDir) {
  console.error('usage: node view_test.mjs STUDY_BIN SOURCE_DIR OUT_DIR');
  process.exit(1);
}
if (!fs.existsSync(CHROMIUM)) {
  console.log(`SKIP: ${CHROMIUM} is not installed (scripts/install-deps installs chromium)`);
  process.exit(77);
}
let chromium, PNG;
try {
  ({ chromium } = await import('playwright-core'));
  ({ PNG } = (await import('pngjs')).default);
} catch (e) {
  console.error(`FAIL: ${e.message}; run scripts/install-deps (npm ci in tests/browser)`);
  process.exit(1);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures += 1;
}

fs.mkdirSync(outDir, { recursive: true });
const individual = path.join(sourceDir, 'configs/gaits/cmaes_flat_coupled_many.yaml');
const page = path.join(outDir, 'view_test.html');
const record = path.join(outDir, 'view_test_record.csv');
const started = Date.now();
console.log(execFileSync(studyBin, ['view', individual, '--runs', '2', '--out', page]).toString().trim());
execFileSync(studyBin, ['replay', individual, '--runs', '1', '--record', record]);
console.log(`page and reference recording in ${((Date.now() - started) / 1000).toFixed(1)} s`);

// The reference torso track: `study replay --record`, the first run (seed 0 in both).
const [header, ...rows] = fs.readFileSync(record, 'utf8').trim().split('\n');
const columns = header.split(',');
const torsoColumns = ['torso_x', 'torso_y', 'torso_z'].map((c) => columns.indexOf(c));
const reference = rows.map((r) => r.split(',').map(Number));
function referenceTorso(t) {
  const row = reference.find((r) => Math.abs(r[0] - t) < 1e-6);
  return row && torsoColumns.map((c) => row[c]);
}

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'walkopt-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: CHROMIUM,
  headless: true,
  viewport: { width: 1000, height: 640 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run'],
});
try {
  // Offline: the page must not ask for anything beyond its own file.
  const requests = [];
  await context.route('**/*', (route) => {
    const url = route.request().url();
    if (url.startsWith('file://')) return route.continue();
    requests.push(url);
    return route.abort();
  });
  const tab = context.pages()[0] || await context.newPage();
  const errors = [];
  tab.on('pageerror', (e) => errors.push(e.message));
  tab.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  await tab.goto('file://' + page);
  const status = tab.locator('#status');
  await tab.waitForFunction(() => {
    const s = document.getElementById('status');
    return s.dataset.state !== 'loading' && Number(s.dataset.rendered || 0) >= 1;
  }, null, { timeout: 30000 });
  const ds = await status.evaluate((s) => ({ ...s.dataset, text: s.textContent }));
  console.log(`page status: ${ds.text}; rendered ${ds.rendered} frames`);
  check(ds.state === 'ready', `page ready (state ${ds.state}: ${ds.text})`);
  check(ds.episodes === '2', `2 episodes loaded (${ds.episodes})`);
  check(ds.bodies === '26', `13 bodies per robot loaded (${ds.bodies} in all)`);
  check(Number(ds.frames) === 2 * reference.length,
    `frames loaded: ${ds.frames}, replay --record has ${reference.length} per run`);

  // The crop of the 3-D scene no page element covers: below the panel and the status line,
  // above the controls, the page's full width.
  const boxes = await tab.evaluate(() => Object.fromEntries(['panel', 'status', 'controls'].map(
    (id) => [id, document.getElementById(id).getBoundingClientRect().toJSON()])));
  const shadow = 6;  // the panels' box-shadow reaches 5 px beyond them
  const top = Math.ceil(Math.max(boxes.panel.bottom, boxes.status.bottom)) + shadow;
  const sceneClip = { x: 0, y: top, width: 1000,
    height: Math.floor(boxes.controls.top) - shadow - top };
  check(sceneClip.height > 200, `the scene crop is ${sceneClip.width} x ${sceneClip.height} px`);
  const scrubber = tab.locator('#scrubber');
  const readState = () => status.evaluate((s) => ({ time: Number(s.dataset.time),
    torso: s.dataset.torso.split(',').map(Number) }));
  await scrubber.focus();
  await tab.keyboard.press('Home');
  await tab.waitForTimeout(300);
  const shotStart = await tab.screenshot({ path: path.join(outDir, 'view_test_start.png'),
    clip: sceneClip });
  const atStart = await readState();
  // A click a third of the way along the scrubber (about 5 s), then 4 steps of one tick.
  const box = await scrubber.boundingBox();
  await tab.mouse.click(box.x + box.width / 3, box.y + box.height / 2);
  const clicked = await readState();
  for (let i = 0; i < 4; ++i) await tab.keyboard.press('ArrowRight');
  await tab.waitForTimeout(300);
  const shotLater = await tab.screenshot({ path: path.join(outDir, 'view_test_later.png'),
    clip: sceneClip });
  const later = await readState();
  check(clicked.time > 3 && clicked.time < 7, `a click on the scrubber went to ${clicked.time} s`);
  check(Math.abs(later.time - clicked.time - 0.1) < 1e-6,
    `4 arrow keys stepped 4 ticks: ${clicked.time} -> ${later.time} s`);
  for (const state of [atStart, clicked, later]) {
    const expected = referenceTorso(state.time);
    const error = Math.max(...state.torso.map((v, i) => Math.abs(v - expected[i])));
    check(error < 2e-4, `torso at ${state.time} s ${state.torso} matches replay --record ` +
      `${expected.map((v) => v.toFixed(4))} (max error ${error.toExponential(1)} m)`);
  }
  const moved = later.torso[0] - atStart.torso[0];
  check(moved > 0.3, `the robot walked ${moved.toFixed(3)} m forward by ${later.time} s`);
  const rowEnd = await tab.locator('#episodes tbody tr').first().locator('td').nth(6).textContent();
  await tab.keyboard.press('End');
  await tab.waitForTimeout(200);
  const ended = await tab.locator('#episodes tbody tr').first().locator('td').nth(6).textContent();
  check(rowEnd === '' && ended.length > 0, `the end reason shows at the end: '${ended}'`);

  // The scene's screenshots: real content (many colours, not one flat fill) and different at 0 s
  // and later.
  // The robots: their links are the scene's only saturated colours (orange and blue; the sky,
  // the ground and the thin trails are grey, pale or a few pixels), about 1.6% of the crop.
  const a = PNG.sync.read(shotStart), b = PNG.sync.read(shotLater);
  const colours = new Set();
  let differing = 0, robotA = 0, robotB = 0;
  const saturated = (d, i) => Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 80;
  for (let i = 0; i < a.data.length; i += 4) {
    colours.add((a.data[i] << 16) | (a.data[i + 1] << 8) | a.data[i + 2]);
    robotA += saturated(a.data, i);
    robotB += saturated(b.data, i);
    const d = Math.abs(a.data[i] - b.data[i]) + Math.abs(a.data[i + 1] - b.data[i + 1]) +
      Math.abs(a.data[i + 2] - b.data[i + 2]);
    if (d > 30) differing += 1;
  }
  const share = differing / (a.width * a.height);
  check(colours.size > 200, `scene not blank: ${colours.size} colours`);
  const pixels = a.width * a.height;
  check(Math.min(robotA, robotB) > 0.005 * pixels, `the robots show in the scene: ` +
    `${(100 * robotA / pixels).toFixed(2)}% and ${(100 * robotB / pixels).toFixed(2)}% of its pixels`);
  check(share > 0.01, `the scene at 0 s and ${later.time} s differs in ${(100 * share).toFixed(1)}% of pixels`);
  const rendered = Number(await status.getAttribute('data-rendered'));
  check(rendered > Number(ds.rendered), `kept rendering (${rendered} frames)`);
  check(errors.length === 0, `no page errors${errors.length ? ': ' + errors.join(' | ') : ''}`);
  check(requests.length === 0, `no network requests${requests.length ? ': ' + requests : ''}`);
} finally {
  await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
console.log(failures ? `${failures} check(s) failed` : 'all checks passed');
process.exit(failures ? 1 : 0);
