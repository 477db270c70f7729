import { chromium } from 'playwright-core';
import { findChromium, WEBGPU_LAUNCH_ARGS } from './scripts/chromium.mjs';
import { startViteServer } from './tools/browser/server';

const { server, url } = await startViteServer();
const browser = await chromium.launch({ executablePath: findChromium() ?? undefined, args: WEBGPU_LAUNCH_ARGS, headless: true });
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('pageerror', (e) => console.error('page error:', e.message));
  page.on('console', (m) => m.type() === 'error' && console.error('console:', m.text()));
  for (const id of process.argv.slice(2)) {
    for (const mode of ['WebGL', 'WebGPU']) {
      await page.goto(`${url}/src/lab/index.html#/${id}${mode === 'WebGPU' ? '?renderer=WebGPU' : ''}`);
      await page.waitForFunction(() => !!document.body.dataset.rendered, null, { timeout: 300000 });
      await page.waitForFunction((m) => (document.querySelector<HTMLElement>('.lab-viewport')?.dataset.backend ?? '').startsWith(m), mode === 'WebGPU' ? 'webgpu' : 'webgl', { timeout: 300000 });
      await page.locator('.lil-controller[data-option="renderer"]').scrollIntoViewIfNeeded();
      await page.waitForTimeout(1500);
      await page.screenshot({ path: `/tmp/lr/shot-${id}-${mode}.png` });
      console.log('wrote', id, mode);
    }
  }
} finally {
  await browser.close();
  await server.close();
}
