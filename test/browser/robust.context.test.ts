// The WebGL context, lost and given back, on every page that draws in the lab's view: while it
// is lost the page says so in words (and core/glContext's contextLost() is true); once it is
// restored the page draws the same picture again, with no flood of console warnings; leaving a
// page gives its context back (forceContextLoss), so that a long session of page changes never
// gets "Too many active WebGL contexts"; a storm of size changes costs at most one frame's draws
// per animation frame.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { answers, frames, go, openTab, PAGE_IDS, renders, VIEW_PAGES, type LabTab } from './robustLab';

/** Before the lab's first script: every WebGL context a lab view makes, and draw calls per animation frame. */
function instrument() {
  const w = window as unknown as Record<string, unknown>;
  const made: { canvas: HTMLCanvasElement; gl: WebGL2RenderingContext }[] = [];
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    const gl = (getContext as (t: string, ...r: unknown[]) => unknown).call(this, type, ...rest) as WebGL2RenderingContext | null;
    if (gl && type === 'webgl2' && this.classList.contains('lab-canvas') && !made.some((m) => m.gl === gl)) made.push({ canvas: this, gl });
    return gl;
  } as typeof getContext;
  w.__contexts = () => made.map((m) => ({ attached: m.canvas.isConnected, lost: m.gl.isContextLost() }));
  let draws = 0;
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
  for (const f of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
    const original = proto[f];
    proto[f] = function (this: unknown, ...a: unknown[]) {
      draws++;
      return original.apply(this, a);
    };
  }
  const perFrame: number[] = [];
  const tick = () => {
    perFrame.push(draws);
    draws = 0;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  w.__drawsPerFrame = () => perFrame.splice(0);
}

const canvas = (page: Page) => page.locator('.lab-viewport canvas.lab-canvas').first();
/** The canvas's own pixels (its drawing buffer is preserved), without what the page shows over it. */
const picture = async (page: Page) => {
  await frames(page, 4);
  const url = await canvas(page).evaluate((c) => (c as HTMLCanvasElement).toDataURL('image/png'));
  return PNG.sync.read(Buffer.from(url.split(',')[1], 'base64'));
};
/** Mean and worst channel difference /255 of two pictures of one size. */
function differ(a: PNG, b: PNG): { mean: number; worst: number } {
  expect([b.width, b.height]).toEqual([a.width, a.height]);
  let sum = 0;
  let worst = 0;
  for (let i = 0; i < a.data.length; i += 4)
    for (let c = 0; c < 3; c++) {
      const d = Math.abs(a.data[i + c] - b.data[i + c]);
      sum += d;
      worst = Math.max(worst, d);
    }
  return { mean: sum / ((a.data.length / 4) * 3), worst };
}

let tab: LabTab;
beforeAll(async () => {
  tab = await openTab('#/branches', { width: 960, height: 640 }, instrument);
});
afterAll(async () => tab?.close());

// A still picture: no turntable, no spinning probe, no moving light (the demo states are still already).
const STILL: Partial<Record<(typeof VIEW_PAGES)[number], string>> = { scene: '?turntable=false' };

describe.each(VIEW_PAGES)('the %s page, its context lost and restored', (id) => {
  it('says so while it is lost, then draws the same picture again without a flood of warnings', async () => {
    const { page } = tab;
    await go(page, `#/${id}${STILL[id] ?? ''}`);
    expect(await renders(page, id)).toBe(true);
    if (id === 'branches') await page.waitForFunction(() => document.body.dataset.measured === 'branches', null, { timeout: 180_000 });
    const before = await picture(page);
    const warningsBefore = tab.console.length;
    await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.lab-viewport canvas.lab-canvas')!;
      const ext = c.getContext('webgl2')!.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose = ext;
      ext.loseContext();
    });
    await page.waitForFunction(() => document.body.dataset.contextLost === '1', null, { timeout: 10_000 });
    expect(await page.locator('.view-notice').textContent()).toMatch(/WebGL context away.*nothing is drawn until/);
    await frames(page, 3);
    expect(await answers(page)).toBe(true);
    if (id === 'branches') await page.evaluate(() => delete document.body.dataset.measured);
    await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
    await page.waitForFunction(() => document.body.dataset.contextLost === undefined, null, { timeout: 10_000 });
    expect(await page.locator('.view-notice').isHidden()).toBe(true);
    if (id === 'branches') await page.waitForFunction(() => document.body.dataset.measured === 'branches', null, { timeout: 180_000 });
    const after = await picture(page);
    const d = differ(before, after);
    expect(d.mean, `${id}: mean difference /255`).toBeLessThan(0.5);
    expect(d.worst, `${id}: worst pixel /255`).toBeLessThanOrEqual(8);
    const warnings = tab.console.slice(warningsBefore);
    expect(warnings.length, `${id}: console warnings after the loss: ${warnings.slice(0, 5).join(' | ')}`).toBeLessThanOrEqual(4);
    expect(tab.errors).toEqual([]);
  });
});

describe('leaving a page', () => {
  it('gives its WebGL context back: after two rounds over every page no view context is left alive, and the browser never dropped one', async () => {
    const { page } = tab;
    for (let round = 0; round < 2; round++)
      for (const id of PAGE_IDS) {
        await go(page, `#/${id}`);
        expect(await renders(page, id), id).toBe(true);
      }
    await go(page, '#/branches');
    expect(await renders(page, 'branches')).toBe(true);
    type Made = { attached: boolean; lost: boolean }[];
    const contexts = await page.evaluate(() => (window as unknown as { __contexts: () => Made }).__contexts());
    expect(contexts.length).toBeGreaterThan(2 * VIEW_PAGES.length);
    // Exactly one alive: the page on screen's; every detached one was given back.
    expect(contexts.filter((c) => !c.lost)).toEqual([{ attached: true, lost: false }]);
    expect(contexts.filter((c) => c.attached)).toHaveLength(1);
    expect(tab.console.filter((l) => /Too many active WebGL contexts/.test(l))).toEqual([]);
    expect(tab.errors).toEqual([]);
  });
});

describe('a storm of size changes', () => {
  it('costs at most one frame of draws per animation frame, and the page answers at once after it', async () => {
    const { page } = tab;
    await go(page, '#/lighting');
    expect(await renders(page, 'lighting')).toBe(true);
    await frames(page, 10);
    const drawsPerFrame = () => page.evaluate(() => (window as unknown as { __drawsPerFrame: () => number[] }).__drawsPerFrame());
    await drawsPerFrame();
    await frames(page, 20);
    const steady = Math.max(...(await drawsPerFrame()));
    expect(steady).toBeGreaterThan(0);
    for (let i = 0; i < 40; i++) await page.setViewportSize({ width: 700 + ((i * 37) % 400), height: 500 + ((i * 53) % 240) });
    await page.setViewportSize({ width: 960, height: 640 });
    expect(await answers(page)).toBe(true);
    await frames(page, 3);
    const storm = await drawsPerFrame();
    expect(Math.max(...storm), `draws per frame in the storm (steady: ${steady})`).toBeLessThanOrEqual(steady);
    const { width } = await page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.lab-viewport canvas.lab-canvas')!;
      return { width: c.width / c.getBoundingClientRect().width };
    });
    expect(width).toBeCloseTo(1, 2); // the last size was applied
    expect(tab.errors).toEqual([]);
  });
});
