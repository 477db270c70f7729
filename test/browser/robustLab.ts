import { chromium, type Page } from 'playwright-core';
import { inject } from 'vitest';
import { mulberry32 } from '../shared/random';

// What the reliability tests (robust*.test.ts) share: the lab's pages, a seeded generator, a
// tab that records what the page threw and printed, and the checks every hostile case makes.

/** Every page of the lab, by its route id (src/lab/pages/<id>). */
export const PAGE_IDS = ['lighting', 'textures', 'procedural', 'scene', 'materials', 'branches', 'exercises', 'editor', 'teacher'] as const;
/** The pages that draw in the lab's viewport (core/viewport.ts): the Exercises page grades off-screen. */
export const VIEW_PAGES = ['lighting', 'textures', 'procedural', 'scene', 'materials', 'branches', 'editor'] as const;

/** The seeded generator of the hostile cases (mulberry32), so that a failing case can be replayed from its seed. */
export const rng = mulberry32;

export interface LabTab {
  page: Page;
  /** Uncaught errors of the page (pageerror), in order. */
  errors: string[];
  /** Console warnings and errors, in order. */
  console: string[];
  close(): Promise<void>;
}

const START_MS = 180_000;

/** A fresh tab at the lab (no hash: its first page), once that page has drawn. */
export async function openTab(hash = '#/lighting', size = { width: 960, height: 640 }, init?: () => void): Promise<LabTab> {
  const browser = await chromium.connect(inject('wsEndpoint'));
  const context = await browser.newContext({ viewport: size, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const errors: string[] = [];
  const consoleLines: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'warning' || m.type() === 'error') consoleLines.push(m.text());
  });
  if (init) await page.addInitScript(init);
  await page.goto(`${inject('baseURL')}/src/lab/index.html${hash}`, { waitUntil: 'commit', timeout: START_MS });
  await page.waitForSelector('.lab-nav', { timeout: START_MS });
  if (!(await page.evaluate(() => !!document.createElement('canvas').getContext('webgl2')))) throw new Error('Chromium gave no WebGL2 context: the lab needs WebGL2.');
  await page.waitForFunction(() => !!document.body.dataset.rendered, null, { timeout: START_MS });
  return { page, errors, console: consoleLines, close: () => browser.close() };
}

/** Goes to `hash` (a remount, even for the same address) without waiting for anything. */
export const go = (page: Page, hash: string) =>
  page.evaluate((h) => {
    delete document.body.dataset.rendered;
    if (location.hash === h) dispatchEvent(new HashChangeEvent('hashchange'));
    else location.hash = h;
  }, hash);

/** Waits for the page's rendered signal; false if it did not come within `ms`. */
export const renders = (page: Page, id: string, ms = 120_000) =>
  page
    .waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: ms, polling: 50 })
    .then(() => true)
    .catch(() => false);

/** The page still answers: a trivial script comes back within `ms`. */
export async function answers(page: Page, ms = 1000): Promise<boolean> {
  const t = Date.now();
  const ok = await Promise.race([page.evaluate(() => 1 + 1).then((v) => v === 2), new Promise<false>((r) => setTimeout(() => r(false), ms))]);
  return ok && Date.now() - t <= ms;
}

/** The status line's messages (each a .lab-status-error). */
export const statusLines = (page: Page) => page.locator('.lab-status .lab-status-error').allTextContents();

/** Markup that would leave traces if it were ever parsed: an element with id and class `marker` and text `marker`, a handler and a script setting window.__<marker>. */
export const markup = (marker: string) => `<img src=x class="${marker}" onerror="window.__${marker}=1"><b id="${marker}">${marker}</b><script>window.__${marker}=2</script>`;

/** How many traces of markup(marker) the page holds: elements made from it (by id, class or exact text) and its scripts run. */
export const injected = (page: Page, marker: string) =>
  page.evaluate((m) => {
    let n = document.getElementById(m) ? 1 : 0;
    n += document.getElementsByClassName(m).length;
    for (const e of document.body.querySelectorAll('*')) if (e.textContent === m) n++;
    return n + ((window as unknown as Record<string, unknown>)[`__${m}`] !== undefined ? 1 : 0);
  }, marker);

/** Animation frames: whatever changed has been drawn. */
export const frames = (page: Page, n = 2) =>
  page.evaluate((count) => new Promise<void>((r) => {
    let left = count;
    const step = () => (--left <= 0 ? r() : requestAnimationFrame(step));
    requestAnimationFrame(step);
  }), n);
