import { chromium, type Page } from 'playwright-core';
import { inject } from 'vitest';

// Driving the Shader editor page as a user does (typing, controls, buttons), and reading
// what it shows: the editor's text, the compile verdict, the canvas's pixels. Every wait is
// on an event the page raises (its rendered signal, its compile counter), never on a time.

export interface Rgba {
  width: number;
  height: number;
  data: Uint8Array;
}

/** Opens the lab at `hash` and waits for the editor's rendered signal (the first load of a fresh Vite server is slow: minutes, on an event). */
export async function openEditor(hash: string, size = { width: 1280, height: 800 }) {
  const browser = await chromium.connect(inject('wsEndpoint'));
  const page = await browser.newPage({ viewport: size, acceptDownloads: true });
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`${inject('baseURL')}/src/lab/index.html${hash}`, { timeout: 240_000 });
  if (!(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')))) throw new Error('Chromium gave no WebGL2 context: the lab needs WebGL2.');
  await page.waitForFunction(() => document.body.dataset.rendered === 'editor' && !!document.querySelector('.editor-layout[data-compiles]'), null, { timeout: 240_000 });
  return { page, browser, errors, close: () => browser.close() };
}

export const compiles = (page: Page) => page.evaluate(() => Number((document.querySelector('.editor-layout') as HTMLElement).dataset.compiles));
export const verdict = (page: Page) => page.evaluate(() => (document.querySelector('.editor-layout') as HTMLElement).dataset.compile);
export const editorText = (page: Page) =>
  page.evaluate(() => {
    const el = document.querySelector('.lab-code-editor') as unknown as { labCodeEditor: { getValue(): string } } | null;
    if (!el) throw new Error(`no code editor on the page (at ${location.hash}; it shows: ${document.querySelector('.lab-stage')?.textContent?.slice(0, 300)})`);
    return el.labCodeEditor.getValue();
  });

/** Waits until the page has compiled more than `count` times. */
export async function compiledAfter(page: Page, count: number): Promise<string> {
  await page.waitForFunction((n) => Number((document.querySelector('.editor-layout') as HTMLElement).dataset.compiles) > n, count, { timeout: 120_000 });
  return (await verdict(page))!;
}

/** Types `text` over the whole editor (select all, insert) and compiles it (Ctrl+Enter); returns the verdict. */
export async function typeAndCompile(page: Page, text: string): Promise<string> {
  const before = await compiles(page);
  await page.locator('.cm-content').click();
  await page.keyboard.press('Control+A');
  await page.keyboard.insertText(text);
  await page.keyboard.press('Control+Enter');
  return compiledAfter(page, before);
}

/** Runs `act` and waits for the compile it causes (a control that needs a program: mode, lights). */
export async function andCompiled(page: Page, act: () => Promise<unknown>): Promise<string> {
  const before = await compiles(page);
  await act();
  return compiledAfter(page, before);
}

/** The view canvas's pixels (WebGL canvas drawn into a 2D canvas; preserveDrawingBuffer keeps the frame). */
export async function viewPixels(page: Page, selector = '.editor-canvas canvas'): Promise<Rgba> {
  // Settled (no compile or check of the editor's queued: data-busy), then two animation
  // frames: the frame after a change has been drawn.
  await page.waitForFunction(() => !document.querySelector('.editor-layout[data-busy]'), null, { timeout: 120_000 });
  const r = await page.evaluate(async (sel) => {
    await new Promise((res) => requestAnimationFrame(() => requestAnimationFrame(res)));
    const c = document.querySelector(sel) as HTMLCanvasElement;
    const ctx = Object.assign(document.createElement('canvas'), { width: c.width, height: c.height }).getContext('2d')!;
    ctx.drawImage(c, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let s = '';
    for (let i = 0; i < d.length; i += 8192) s += String.fromCharCode(...d.subarray(i, i + 8192));
    return { width: c.width, height: c.height, b64: btoa(s) };
  }, selector);
  return { width: r.width, height: r.height, data: new Uint8Array(Buffer.from(r.b64, 'base64')) };
}

export const pixel = (p: Rgba, x: number, y: number): [number, number, number] => {
  const i = (Math.round(y) * p.width + Math.round(x)) * 4;
  return [p.data[i], p.data[i + 1], p.data[i + 2]];
};

/** Largest channel difference between two pictures of one size, /255. */
export function maxDiff(a: Rgba, b: Rgba): number {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`sizes differ: ${a.width}×${a.height} and ${b.width}×${b.height}`);
  let m = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) m = Math.max(m, Math.abs(a.data[i + c] - b.data[i + c]));
  return m;
}

/** The lil-gui controller named `name` in the side panel. */
export const control = (page: Page, name: string) => page.locator('.lil-controller', { has: page.locator('.lil-name', { hasText: new RegExp(`^${name}$`) }) });
