import { chromium } from 'playwright-core';
import { findChromium, LAUNCH_ARGS } from '/work/wt/lab-lights/scripts/chromium.mjs';
import { startViteServer } from '/work/wt/lab-lights/tools/browser/server';
const { server, url } = await startViteServer();
const browser = await chromium.launch({ executablePath: findChromium() ?? undefined, args: LAUNCH_ARGS, headless: true });
try {
  const page = await browser.newPage({ viewport: { width: 1100, height: 720 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => (m.type() === 'error' || m.type() === 'warning') && console.error('console:', m.text()));
  for (const [hash, out] of [['#/scene?demo=many-lights', '/tmp/ll-many.png'], ['#/scene?demo=many-lights&debugView=lightCount', '/tmp/ll-count.png'], ['#/scene?demo=drop-in', '/tmp/ll-dropin.png'], ['#/scene?demo=many-lights-three', '/tmp/ll-three.png']]) {
    const t0 = Date.now();
    await page.goto(`${url}/src/lab/index.html${hash}`, { waitUntil: 'commit', timeout: 240000 });
    await page.waitForFunction(() => document.body.dataset.rendered === 'scene', null, { timeout: 240000 });
    await page.waitForTimeout(4000);
    console.error(hash, 'rendered after', Date.now() - t0, 'ms; readout', await page.locator('.scene-frame-time').textContent(), '; status', await page.locator('.lab-status').textContent(), '; programs', await page.locator('.scene-programs').textContent());
    await page.screenshot({ path: out, timeout: 180000 });
  }
} finally {
  await browser.close();
  await server.close();
}
