// The viewer page (`limitsurf view`) in a real browser: Debian's Chromium, headless, on
// SwiftShader, driven by playwright-core. The pages are made by the CLI binary
// (LIMITSURF_CLI, default target/debug/limitsurf) and opened from file://.
//
//   LIMITSURF_CLI=target/debug/limitsurf node --test web/tests/
//
// Without Chromium or the binary every test fails, saying what to install or build.
import { test, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { andRedraw, launch, openPage } from './browser.mjs';
import { decodePng } from './png.mjs';

const ROOT = fileURLToPath(new URL('../..', import.meta.url));
const CLI = resolve(ROOT, process.env.LIMITSURF_CLI || 'target/debug/limitsurf');
const SIZE = { width: 800, height: 600 };

// Pages and CPU pictures of the same meshes: fan-8 (one valence-8 EV) at level 2 under
// the 1-ring family at λ = 0.9, whose long spokes make the polar artifact plain, and the
// cube (eight EVs) under Catmull-Clark for cycling through EVs.
async function prepare() {
  if (!existsSync(CLI)) {
    throw new Error(`no limitsurf binary at ${CLI}: build it (cargo build) or set LIMITSURF_CLI`);
  }
  const dir = mkdtempSync(join(tmpdir(), 'limitsurf-viewer-'));
  const run = (...args) => execFileSync(CLI, args, { stdio: ['ignore', 'pipe', 'pipe'] });
  run('shape', 'fan-8', '-o', join(dir, 'fan.obj'));
  run('shape', 'cube', '-o', join(dir, 'cube.obj'));
  const fan = [join(dir, 'fan.obj'), '-n', '2', '--scheme', 'bounded:lambda=0.9'];
  run('view', ...fan, '-o', join(dir, 'fan.html'));
  run('view', join(dir, 'cube.obj'), '-n', '2', '--methods', 'exact,uniform', '-o', join(dir, 'cube.html'));
  const cpu = {};
  for (const method of ['uniform', 'exact']) {
    const out = join(dir, `cpu-${method}.png`);
    run('render', ...fan, '--method', method, '--color', 'deviation', '--view', 'top',
      '--width', String(SIZE.width), '--height', String(SIZE.height), '-o', out);
    cpu[method] = decodePng(readFileSync(out));
  }
  const browser = await launch();
  return { dir, browser, cpu, fan: pathToFileURL(join(dir, 'fan.html')).href, cube: pathToFileURL(join(dir, 'cube.html')).href };
}
const ready = prepare();
after(async () => {
  const r = await ready.catch(() => null);
  if (r) {
    await r.browser.close();
    rmSync(r.dir, { recursive: true, force: true });
  }
});

/// The page's embedded data (the JSON in #limitsurf-data).
function pageData(url) {
  const html = readFileSync(fileURLToPath(url), 'utf8');
  const open = '<script type="application/json" id="limitsurf-data">';
  const start = html.indexOf(open) + open.length;
  return JSON.parse(html.slice(start, html.indexOf('</script>', start)));
}

/// The canvas's pixels, read by the page itself (the drawing buffer is preserved), so
/// that the control panel, legend and status line are not in them.
async function canvasPixels(tab) {
  const url = await tab.evaluate(() => document.getElementById('view').toDataURL('image/png'));
  return decodePng(Buffer.from(url.split(',')[1], 'base64'));
}

const isBackground = (rgb, p) => rgb[3 * p] > 247 && rgb[3 * p + 1] > 247 && rgb[3 * p + 2] > 247;
function surfaceShare({ rgb, width, height }) {
  let n = 0;
  for (let p = 0; p < width * height; p++) if (!isBackground(rgb, p)) n++;
  return n / (width * height);
}
/// The share of pixels that differ by more than 24 levels in a channel.
function changed(a, b) {
  assert.equal(a.rgb.length, b.rgb.length);
  let n = 0;
  for (let p = 0; p < a.width * a.height; p++) {
    const d = [0, 1, 2].some((k) => Math.abs(a.rgb[3 * p + k] - b.rgb[3 * p + k]) > 24);
    if (d) n++;
  }
  return n / (a.width * a.height);
}
const click = (tab, selector) => andRedraw(tab, () => tab.click(selector));

async function open(url) {
  const { browser } = await ready;
  return openPage(browser, url, SIZE);
}

test('the page draws a shaded surface and reports no errors', async () => {
  const { fan } = await ready;
  const { tab, problems } = await open(fan);
  const image = await canvasPixels(tab);
  assert.equal(image.width, SIZE.width);
  const share = surfaceShare(image);
  assert.ok(share > 0.08, `the surface covers ${share} of the canvas`);
  // Smooth shading: many grey levels, not one flat colour.
  const levels = new Set();
  for (let p = 0; p < image.width * image.height; p++) if (!isBackground(image.rgb, p)) levels.add(image.rgb[3 * p]);
  assert.ok(levels.size > 40, `${levels.size} shades`);
  const status = await tab.textContent('#status');
  assert.match(status, /^exact · [0-9,]+ triangles · max normal deviation [0-9.]+° · max distance/);
  assert.equal(await tab.isHidden('#legend'), true);
  assert.deepEqual(problems, []);
  await tab.close();
});

test('switching the method changes the picture near the EV', async () => {
  const { fan } = await ready;
  const { tab, problems } = await open(fan);
  await click(tab, '#frame-ev');
  await click(tab, '#method-uniform');
  const uniform = await canvasPixels(tab);
  assert.match(await tab.textContent('#status'), /^uniform · 2,304 triangles/);
  await click(tab, '#method-exact');
  const exact = await canvasPixels(tab);
  const share = changed(uniform, exact);
  assert.ok(share > 0.02, `only ${share} of the pixels changed`);
  assert.deepEqual(problems, []);
  await tab.close();
});

test('polygon edges and the control cage toggle on and off', async () => {
  const { fan } = await ready;
  const { tab, problems } = await open(fan);
  const plain = await canvasPixels(tab);
  for (const toggle of ['#edges', '#cage']) {
    await click(tab, toggle);
    const on = await canvasPixels(tab);
    const share = changed(plain, on);
    assert.ok(share > 0.01, `${toggle}: only ${share} of the pixels changed`);
    await click(tab, toggle);
    assert.ok(changed(plain, await canvasPixels(tab)) < 0.001, `${toggle} off again is the first picture`);
  }
  // The keyboard does the same.
  await andRedraw(tab, () => tab.keyboard.press('e'));
  assert.equal((await tab.evaluate(() => window.viewerState())).edges, true);
  assert.deepEqual(problems, []);
  await tab.close();
});

test('the EV button frames the nearest EV, then each of the others in turn', async () => {
  const { cube } = await ready;
  const data = pageData(cube);
  const { tab, problems } = await open(cube);
  const start = await tab.evaluate(() => window.viewerState());
  const before = await canvasPixels(tab);
  const distance = (ev) => Math.hypot(...ev.target.map((x, k) => x - start.target[k]));
  const nearest = data.evs.reduce((a, b) => (distance(b) < distance(a) ? b : a));
  await click(tab, '#frame-ev');
  const first = await tab.evaluate(() => window.viewerState());
  assert.equal(first.ev, nearest.vertex);
  assert.ok(first.dist < start.dist, `the camera moved in: ${start.dist} → ${first.dist}`);
  assert.deepEqual(first.target.map((x) => x.toFixed(9)), nearest.target.map((x) => x.toFixed(9)));
  assert.ok(changed(before, await canvasPixels(tab)) > 0.05, 'the picture changed');
  assert.match(await tab.textContent('#status'), /EV 1 of 8 \(vertex \d+, valence 3\)/);
  const seen = [first.ev];
  for (let i = 1; i < 8; i++) {
    await click(tab, '#frame-ev');
    seen.push((await tab.evaluate(() => window.viewerState())).ev);
  }
  assert.equal(new Set(seen).size, 8, `EVs framed: ${seen}`);
  await click(tab, '#frame-ev');
  assert.equal((await tab.evaluate(() => window.viewerState())).ev, first.ev, 'the cycle starts over');
  assert.deepEqual(problems, []);
  await tab.close();
});

test('the mouse orbits, pans and zooms', async () => {
  const { fan } = await ready;
  const { tab, problems } = await open(fan);
  const state = () => tab.evaluate(() => window.viewerState());
  const drag = async (shift) => {
    if (shift) await tab.keyboard.down('Shift');
    await tab.mouse.move(500, 300);
    await tab.mouse.down();
    await tab.mouse.move(560, 330, { steps: 4 });
    await tab.mouse.up();
    if (shift) await tab.keyboard.up('Shift');
  };
  const start = await state();
  await andRedraw(tab, () => drag(false));
  const orbited = await state();
  assert.ok(orbited.az !== start.az && orbited.el !== start.el, 'a drag orbits');
  assert.deepEqual(orbited.target, start.target);
  await andRedraw(tab, () => drag(true));
  const panned = await state();
  assert.notDeepEqual(panned.target, orbited.target, 'a shift-drag pans');
  assert.equal(panned.az, orbited.az);
  await andRedraw(tab, () => tab.mouse.wheel(0, -240));
  const zoomed = await state();
  assert.ok(zoomed.dist < panned.dist, `the wheel zooms in: ${panned.dist} → ${zoomed.dist}`);
  assert.deepEqual(problems, []);
  await tab.close();
});

// ---- deviation colours against the CPU renderer --------------------------------------

/// The colour map's sRGB colour at t (the page's stops, linear between them, as
/// colormap.rs and the shader do).
function mapColour(stops, t) {
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  return stops[i].map((c, k) => 255 * (c + (x - i) * (stops[i + 1][k] - c)));
}

/// The share of surface pixels in each of `classes` equal steps of the colour scale.
/// Both renderers light a mapped colour c as c · s with s in [0.76, 1] (ambient 0.55
/// plus a Lambert term, in linear light), so each pixel is matched to the map colour
/// it is the closest multiple of; background and dark edge pixels are left out.
function classShares(image, stops, classes = 5, columns = image.width) {
  const samples = Array.from({ length: 256 }, (_, i) => mapColour(stops, i / 255));
  const counts = new Array(classes).fill(0);
  let total = 0;
  for (let y = 0; y < image.height; y++) {
    for (let x = 0; x < columns; x++) {
      const p = y * image.width + x;
      if (isBackground(image.rgb, p)) continue;
      const px = [0, 1, 2].map((k) => image.rgb[3 * p + k]);
      let best = Infinity, bestT = 0;
      samples.forEach((c, i) => {
        const s = Math.min(1.02, Math.max(0.7, (px[0] * c[0] + px[1] * c[1] + px[2] * c[2]) / (c[0] ** 2 + c[1] ** 2 + c[2] ** 2)));
        const r = (px[0] - s * c[0]) ** 2 + (px[1] - s * c[1]) ** 2 + (px[2] - s * c[2]) ** 2;
        if (r < best) [best, bestT] = [r, i / 255];
      });
      if (best > 30 ** 2) continue; // not a map colour: an anti-aliased silhouette or text
      counts[Math.min(classes - 1, Math.floor(bestT * classes))]++;
      total++;
    }
  }
  return counts.map((c) => c / total);
}

/// The CPU picture's columns left of its colour bar: the bar is the rightmost block of
/// non-background columns, after a gap of at least 16 background columns (the surface
/// keeps a 4% margin and the bar 8 pixels; the spaces of the bar's title are narrower).
function viewColumns(image) {
  const empty = (x) => {
    for (let y = 0; y < image.height; y++) if (!isBackground(image.rgb, y * image.width + x)) return false;
    return true;
  };
  let x = image.width - 1;
  while (x > 0 && empty(x)) x--;
  for (let gap = 0; x > 0; x--) {
    gap = empty(x) ? gap + 1 : 0;
    if (gap >= 16) return x;
  }
  throw new Error('no colour bar found in the CPU picture');
}

/// Total variation distance between two distributions over the same classes.
const distance = (a, b) => a.reduce((s, x, i) => s + Math.abs(x - b[i]), 0) / 2;

// The tolerance: the two pictures are the same triangles in the same colours from the
// same camera direction, framed alike (both fit the vertices with a 4% margin), so
// their class shares differ only by rasterization (SwiftShader's multisampling against
// 3×3 supersampling), by the slightly different framing (the page centres the picture
// right of its control panel) and by pixels on class boundaries. Measured (Chromium 156,
// SwiftShader): 0.002 for `uniform`, 0.001 for `exact`. Different methods are 0.6 apart
// (the negative control below). 0.03 leaves 15× the measured difference for another
// browser build's rasterization, and still fails a colouring off by one class on 3% of
// the surface.
const TOLERANCE = 0.03;

test("deviation colours match the CPU renderer's classes", async () => {
  const { fan, cpu } = await ready;
  const data = pageData(fan);
  const { tab, problems } = await open(fan);
  await click(tab, '#deviation');
  await click(tab, '#view-top');
  assert.equal(await tab.isVisible('#legend'), true);
  const shares = {};
  for (const method of ['uniform', 'exact']) {
    await click(tab, `#method-${method}`);
    const page = classShares(await canvasPixels(tab), data.stops);
    const reference = classShares(cpu[method], data.stops, 5, viewColumns(cpu[method]));
    shares[method] = { page, reference };
    const d = distance(page, reference);
    const show = (s) => s.map((x) => x.toFixed(3)).join(' ');
    assert.ok(d <= TOLERANCE, `${method}: page ${show(page)} vs CPU ${show(reference)}: distance ${d.toFixed(3)}`);
    // The legend's scale is the CPU renderer's: 0 to the method's largest deviation.
    const top = data.methods.find((m) => m.name === method).scale_max;
    const ticks = await tab.textContent('#legend-ticks');
    assert.ok(ticks.endsWith(top.toFixed(2)), `legend ${ticks}, scale max ${top}`);
  }
  const control = distance(shares.uniform.page, shares.exact.reference);
  assert.ok(control > 5 * TOLERANCE, `the comparison cannot tell methods apart (${control.toFixed(3)})`);
  assert.deepEqual(problems, []);
  await tab.close();
});
