// Screenshot of a viewer page (`limitsurf view`) in headless Chromium:
//
//   node web/screenshot.mjs PAGE.html OUT.png [--state 'method=exact&edges=1'] [--size 1200x800]
//
// --state presets the page as its URL hash does (method, edges, deviation, cage, view,
// ev, shading, scale); docs/figures/viewer.png is made with the command in the README.
// Needs Debian's chromium (apt-get install -y chromium) and `npm ci --prefix web`.
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { openPage, launch } from './tests/browser.mjs';

const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const [value] = args.splice(i, 2).slice(1);
  return value;
};
const state = option('--state', '');
const [width, height] = option('--size', '1200x800').split('x').map(Number);
const [page, out] = args;
if (!page || !out || !existsSync(page) || !(width > 0 && height > 0)) {
  console.error('usage: node web/screenshot.mjs PAGE.html OUT.png [--state HASH] [--size WxH]');
  process.exit(2);
}
const browser = await launch();
try {
  const url = `${pathToFileURL(resolve(page))}${state ? `#${state}` : ''}`;
  const { tab, problems } = await openPage(browser, url, { width, height });
  await tab.screenshot({ path: out });
  if (problems.length > 0) throw new Error(`the page reported: ${problems.join('; ')}`);
  console.log(`wrote ${out} (${width}×${height})`);
} finally {
  await browser.close();
}
