// Headless Chromium for the viewer's tests and web/screenshot.mjs: Debian's chromium
// driven by playwright-core, on SwiftShader (no GPU needed), and a page opened from
// file:// with its console errors and page errors collected.
import { existsSync } from 'node:fs';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

/// A browser, or an error that says how to install one (never a quiet skip).
export async function launch() {
  if (!existsSync(CHROMIUM)) {
    throw new Error(
      `no Chromium at ${CHROMIUM}: install it with \`apt-get install -y chromium\` ` +
        '(.ci/run does), or point CHROMIUM at a Chromium binary',
    );
  }
  return chromium.launch({
    executablePath: CHROMIUM,
    args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  });
}

/// Open `url` at `size` and wait for the viewer's first frame. `problems` collects every
/// console error and page error, from the start.
export async function openPage(browser, url, size = { width: 800, height: 600 }) {
  const tab = await browser.newPage({ viewport: size, deviceScaleFactor: 1 });
  const problems = [];
  tab.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console: ${m.text()}`);
  });
  tab.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  await tab.goto(url);
  try {
    await tab.waitForFunction(() => window.RENDERED === true, null, { timeout: 30000 });
  } catch (e) {
    throw new Error(`the page never drew (${problems.join('; ') || e.message})`);
  }
  return { tab, problems };
}

/// Run `action` (a click, a key) and wait until the page has drawn a new frame.
export async function andRedraw(tab, action) {
  const before = await tab.evaluate(() => window.FRAMES);
  await action();
  await tab.waitForFunction((n) => window.FRAMES > n, before, { timeout: 10000 });
}
