import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { LIGHT_COUNT_RAMP } from '../../src/index';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';

// The Scene page's "many lights" demo: hundreds of moving point lights of short range, the
// frame-time readout, the light-count view with its legend, and ours alone past 256 lights.
// Waits on the page's own signals (rendered, the overlay's frame counter), never fixed times.
// The lights stand still here (lights.move false), so two frames of one state are one picture.

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const SLOW = { timeout: 150_000 };
const STATE = new URLSearchParams({ demo: 'many-lights', 'lights.move': 'false' });

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;
let shaded: Picture;

beforeAll(async () => {
  lab = await openLab('#/', { width: 1100, height: 720 });
  shaded = await renderedPicture(lab.page, 'scene', STATE);
});
afterAll(async () => lab?.close());

const frameOf = (page: Page) => page.locator('.scene-programs').evaluate((el) => Number((el as HTMLElement).dataset.frame));

/** Waits until `n` more frames are drawn, then reads the canvas. */
async function pictureAfter(page: Page, n: number): Promise<Picture> {
  const f = await frameOf(page);
  await page.waitForFunction((target) => Number(document.querySelector<HTMLElement>('.scene-programs')?.dataset.frame) >= target, f + n, SLOW);
  const url = await page.evaluate(() => document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!.toDataURL('image/png'));
  const { PNG } = await import('pngjs');
  const png = PNG.sync.read(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** Share of pixels whose largest channel difference exceeds 8/255, and the worst channel difference. */
function changed(a: Picture, b: Picture): { share: number; worst: number } {
  let n = 0;
  let worst = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[i + c] - b.data[i + c])));
    worst = Math.max(worst, d);
    if (d > 8) n++;
  }
  return { share: n / (a.data.length / 4), worst };
}

describe('Scene page: hundreds of moving lights', () => {
  it('draws 300 moving lights besides the scene’s own, ours alone, and says why three is not drawn', async () => {
    const lights = await lab.page.locator('.scene-programs').evaluate((el) => Number((el as HTMLElement).dataset.lights));
    expect(lights).toBe(305); // 300 moving + the scene's five
    const note = (await lab.page.locator('.scene-many-note').textContent()) ?? '';
    expect(note).toContain('300 moving lights');
    expect(note).toContain('256');
    expect(await lab.page.locator('.split-label-right:visible').count()).toBe(0); // one picture, no divider
  });

  it('shows the frame time in milliseconds, a median over recent frames', async () => {
    await lab.page.waitForFunction(() => !!document.querySelector<HTMLElement>('.scene-frame-time')?.dataset.ms, null, SLOW);
    const text = (await lab.page.locator('.scene-frame-time').textContent()) ?? '';
    const m = /frame time (\d+(?:\.\d+)?) ms/.exec(text);
    expect(m, text).not.toBeNull();
    expect(Number(m![1])).toBeGreaterThan(0);
    expect(text).toContain('median');
  });

  it('the light-count view changes the picture, with a legend of every stop of LIGHT_COUNT_RAMP', async () => {
    expect(await lab.page.locator('.scene-legend').isVisible()).toBe(false);
    await lab.page.locator('.lil-controller', { hasText: 'light-count view' }).locator('select').selectOption('lightCount');
    const counted = await pictureAfter(lab.page, 2);
    const { share, worst } = changed(shaded, counted);
    expect(share, `share of pixels changed by more than 8/255`).toBeGreaterThan(0.3);
    expect(worst).toBeGreaterThan(100);
    const stops = lab.page.locator('.scene-legend .scene-legend-stop');
    expect(await lab.page.locator('.scene-legend').isVisible()).toBe(true);
    expect(await stops.count()).toBe(LIGHT_COUNT_RAMP.length);
    const shown = await stops.evaluateAll((els) => els.map((e) => ({ label: e.textContent, color: getComputedStyle(e.querySelector('.scene-legend-swatch')!).backgroundColor })));
    shown.forEach((s, i) => {
      const c = LIGHT_COUNT_RAMP[i].color.map((x) => Math.round(x * 255));
      expect(s).toEqual({ label: String(LIGHT_COUNT_RAMP[i].count), color: `rgb(${c.join(', ')})` });
    });
    expect(lab.errors).toEqual([]);
    expect(await lab.page.locator('.lab-status').textContent()).toBe('');
  });

  it('has no serious or critical axe-core violations, legend shown', async () => {
    await lab.page.addScriptTag({ content: AXE });
    const violations = await lab.page.evaluate(async () => {
      const axe = (window as unknown as { axe: { run(ctx: Document, opts: object): Promise<{ violations: { id: string; impact: string | null; help: string }[] }> } }).axe;
      return (await axe.run(document, { resultTypes: ['violations'] })).violations;
    });
    const serious = violations.filter((v) => v.impact === 'serious' || v.impact === 'critical').map((v) => `${v.id}: ${v.help}`);
    expect(serious).toEqual([]);
  });
});
