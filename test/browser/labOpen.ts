import { chromium } from 'playwright-core';
import { inject } from 'vitest';

/**
 * Opens the lab at a route and waits for its first page's rendered signal. The first load
 * of a fresh Vite server transforms every page's modules: on a loaded CPU that takes longer
 * than playwright's 30 s default, so the load is given minutes (it is a wait on an event,
 * not a fixed delay). Fails, never skips, without WebGL2.
 */
export async function openLabPatiently(hash: string, size = { width: 1280, height: 800 }) {
  const browser = await chromium.connect(inject('wsEndpoint'));
  const page = await browser.newPage({ viewport: size });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${inject('baseURL')}/src/lab/index.html${hash}`, { timeout: 240_000 });
  const webgl2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  if (!webgl2) throw new Error('Chromium gave no WebGL2 context: the lab needs WebGL2.');
  await page.waitForFunction(() => !!document.body.dataset.rendered, null, { timeout: 240_000 });
  return { page, browser, errors, close: () => browser.close() };
}
