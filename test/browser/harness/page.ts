import { chromium, type Browser, type Page } from 'playwright-core';
import { inject } from 'vitest';

export interface Pixels {
  width: number;
  height: number;
  /** RGBA, top row first. */
  data: Uint8Array;
}

export interface EncodedPixels {
  width: number;
  height: number;
  base64: string;
}

export const decodePixels = (p: EncodedPixels): Pixels => ({ width: p.width, height: p.height, data: new Uint8Array(Buffer.from(p.base64, 'base64')) });

export interface HarnessPage {
  page: Page;
  browser: Browser;
  /** Calls window.sl.scenes[name](args) in the page and returns its result. */
  call<T>(name: string, args?: unknown): Promise<T>;
  close(): Promise<void>;
}

/** How long a page may take to start: the first load transforms every module (Vite, cold). */
const START_TIMEOUT = 180_000;

/**
 * Opens a harness page (test/browser/page by default) in the shared Chromium: the one with
 * native WebGPU for the WebGPU pages (test/browser/webgpu*). Fails, never skips, when the
 * page cannot get a WebGL2 context.
 */
export async function openHarness(path = '/test/browser/page/index.html', { webgpu = path.startsWith('/test/browser/webgpu') } = {}): Promise<HarnessPage> {
  const browser = await chromium.connect(inject(webgpu ? 'wsEndpointWebGPU' : 'wsEndpoint'));
  const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  // Not the 'load' event: a cold Vite server's first transform of every module can outlast
  // its 30 s default on a busy machine; the page's own ready flag is what counts.
  await page.goto(inject('baseURL') + path, { waitUntil: 'commit', timeout: START_TIMEOUT });
  await page.waitForFunction(() => (window as unknown as { sl?: { ready: boolean } }).sl?.ready === true, null, { timeout: START_TIMEOUT }).catch(() => {
    throw new Error(`harness page did not start: ${errors.join('; ') || 'no error reported'}`);
  });
  const webgl2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  if (!webgl2) throw new Error('Chromium gave no WebGL2 context: the browser tests need WebGL2 (SwiftShader flags in scripts/chromium.mjs).');
  return {
    page,
    browser,
    call: <T>(name: string, args?: unknown) =>
      page.evaluate(
        ([n, a]) => (window as unknown as { sl: { scenes: Record<string, (x: unknown) => unknown> } }).sl.scenes[n as string](a),
        [name, args] as const,
      ) as Promise<T>,
    close: async () => {
      await page.close();
      await browser.close();
    },
  };
}

/**
 * Opens the lab itself (src/lab) at a route, and waits for the page's rendered signal (its
 * first complete frame, or first verdict). Fails, never skips, without WebGL2.
 */
export async function openLab(hash: string, size = { width: 1280, height: 800 }) {
  const browser = await chromium.connect(inject('wsEndpoint'));
  const page = await browser.newPage({ viewport: size });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${inject('baseURL')}/src/lab/index.html${hash}`, { waitUntil: 'commit', timeout: START_TIMEOUT });
  await page.waitForSelector('.lab-nav', { timeout: START_TIMEOUT });
  const webgl2 = await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2'));
  if (!webgl2) throw new Error('Chromium gave no WebGL2 context: the lab needs WebGL2.');
  await page.waitForFunction(() => !!document.body.dataset.rendered, null, { timeout: START_TIMEOUT });
  return { page, browser, errors, close: () => browser.close() };
}

/**
 * Fails, never skips, when the page has no native WebGPU adapter (three's WebGPURenderer
 * would fall back to WebGL2 silently, with only a warning).
 */
export async function assertWebGPU(page: Page): Promise<void> {
  const adapter = await page.evaluate(async () => {
    const gpu = (navigator as unknown as { gpu?: { requestAdapter(): Promise<unknown> } }).gpu;
    return !!gpu && !!(await gpu.requestAdapter());
  });
  if (!adapter) throw new Error('Chromium gave no WebGPU adapter: the WebGPU tests need the flags in scripts/chromium.mjs and an http://127.0.0.1 page.');
}
