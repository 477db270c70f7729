// npx tsx scripts/screenshots.ts [outDir] [pageId…]
// The README's screenshots: each lab page at desktop (1280×800) and phone (390×844) size,
// taken once the page raises its rendered signal (document.body.dataset.rendered).
// With no page ids: the Lighting page, into docs/screenshots/. `all` takes every page in the nav.
import { chromium, type Page } from 'playwright-core';
import { mkdirSync } from 'node:fs';
import { findChromium, LAUNCH_ARGS } from './chromium.mjs';
import { startViteServer } from '../tools/browser/server';

const SIZES = { desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 } } as const;

async function pageIds(page: Page): Promise<string[]> {
  return page.$$eval('.lab-nav a', (links) => links.map((a) => (a as HTMLAnchorElement).hash.replace(/^#\//, '')));
}

const [outDir = 'docs/screenshots', ...asked] = process.argv.slice(2);
mkdirSync(outDir, { recursive: true });
const { server, url } = await startViteServer();
const browser = await chromium.launch({ executablePath: findChromium() ?? undefined, args: LAUNCH_ARGS, headless: true });
try {
  for (const [size, viewport] of Object.entries(SIZES)) {
    const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
    page.on('pageerror', (e) => console.error('page error:', e.message));
    // A fresh Vite server transforms every page's modules on the first load: give it minutes.
    await page.goto(`${url}/src/lab/index.html#/lighting`, { timeout: 300_000 });
    await page.waitForSelector('.lab-nav a', { timeout: 300_000 });
    const ids = asked.length === 0 ? ['lighting'] : asked.includes('all') ? await pageIds(page) : asked;
    for (const id of ids) {
      await page.evaluate((h) => {
        delete document.body.dataset.rendered;
        location.hash = h;
        dispatchEvent(new HashChangeEvent('hashchange'));
      }, `#/${id}`);
      await page.waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: 120_000 });
      const out = `${outDir}/${id}-${size}.png`;
      await page.screenshot({ path: out });
      console.log(`wrote ${out}`);
    }
    await page.close();
  }
} finally {
  await browser.close();
  await server.close();
}
