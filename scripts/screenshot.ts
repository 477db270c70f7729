// npx tsx scripts/screenshot.ts [hash] [out.png] [width] [height]
// Serves the repository with Vite, opens the lab in headless Chromium and saves a screenshot.
import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from './chromium.mjs';
import { startViteServer } from '../tools/browser/server';

const [hash = '#/lighting', out = 'docs/lab.png', w = '1400', h = '860'] = process.argv.slice(2);
const { server, url } = await startViteServer();
const browser = await chromium.launch({ executablePath: findChromium() ?? undefined, args: LAUNCH_ARGS, headless: true });
try {
  const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  await page.goto(`${url}/src/lab/index.html${hash}`);
  await page.waitForTimeout(2500);
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
} finally {
  await browser.close();
  await server.close();
}
