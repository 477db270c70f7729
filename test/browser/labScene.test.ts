import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';
import { textOf } from './harness/labPage';

// The Scene page: glTF models (Draco, decoded offline) with three's material on the left of
// the split and ours (convertToPhongModel, brdf 'three') on the right. Everything here waits
// on the page's own signals — document.body.dataset.rendered and the frame counter on the
// program overlay — never on fixed timeouts (SwiftShader frames take seconds).

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

const OVERLAY = '.scene-programs';
const SLOW = { timeout: 150_000 };

interface Counts {
  three: number;
  ours: number;
  all: number;
  lights: number;
  frame: number;
}

async function counts(page: Page): Promise<Counts> {
  const d = await page.locator(OVERLAY).evaluate((el) => ({ ...(el as HTMLElement).dataset }));
  return { three: Number(d.three), ours: Number(d.ours), all: Number(d.all), lights: Number(d.lights), frame: Number(d.frame) };
}

/** Waits until `n` more frames have been drawn (each frame draws both halves and updates the counts). */
async function frames(page: Page, n: number): Promise<Counts> {
  const { frame } = await counts(page);
  await page.waitForFunction(([sel, f]) => Number(document.querySelector<HTMLElement>(sel as string)?.dataset.frame) >= (f as number), [OVERLAY, frame + n] as const, SLOW);
  return counts(page);
}

/**
 * Largest channel difference between the columns [x0, x1) of two pictures of the same size,
 * and how many channels differ at all.
 */
function columnsDiffer(a: Picture, b: Picture, x0: number, x1: number): { max: number; differing: number } {
  let max = 0;
  let differing = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = x0; x < x1; x++) {
      for (let c = 0; c < 3; c++) {
        const i = (y * a.width + x) * 4 + c;
        const d = Math.abs(a.data[i] - b.data[i]);
        if (d) differing++;
        max = Math.max(max, d);
      }
    }
  }
  return { max, differing };
}

/** Fraction of a picture's pixels more than 16/255 from the page's background (0x0c0f14). */
function notBackground(p: Picture): number {
  let n = 0;
  for (let i = 0; i < p.data.length; i += 4) if (Math.max(Math.abs(p.data[i] - 12), Math.abs(p.data[i + 1] - 15), Math.abs(p.data[i + 2] - 20)) > 16) n++;
  return n / (p.data.length / 4);
}

beforeAll(async () => {
  lab = await openLab('#/scene', { width: 1100, height: 720 });
  await lab.page.waitForFunction(() => document.body.dataset.rendered === 'scene', null, SLOW);
}, 200_000);
afterAll(async () => lab?.close());

describe('the Scene page', () => {
  it('loads the Draco-compressed models with no page error and nothing in the status line', async () => {
    await frames(lab.page, 1);
    expect(lab.errors).toEqual([]);
    expect(await textOf(lab.page, '.lab-status')).toBe('');
    expect(await textOf(lab.page, '.split-label-left')).toMatch(/MeshPhongMaterial/);
    expect(await textOf(lab.page, '.split-label-right')).toMatch(/PhongModelMaterial/);
    // The counter is on screen, with both sides' numbers.
    expect(await textOf(lab.page, OVERLAY)).toMatch(/three\.js \d+ · ours \d+ · all \d+/);
  });

  it("the split is three's full view left of the divider and ours right of it, exactly (max 0/255)", async () => {
    const split = await renderedPicture(lab.page, 'scene', new URLSearchParams());
    const three = await renderedPicture(lab.page, 'scene', new URLSearchParams({ view: 'three.js' }));
    const ours = await renderedPicture(lab.page, 'scene', new URLSearchParams({ view: 'PhongModelMaterial' }));
    // The divider starts at the middle: the split's scissor column is round(width / 2).
    const cut = Math.round(split.width / 2);
    expect(columnsDiffer(split, three, 0, cut)).toEqual({ max: 0, differing: 0 });
    expect(columnsDiffer(split, ours, cut, split.width)).toEqual({ max: 0, differing: 0 });
    // … and the models and ground are in the picture (not an empty view matching an empty view).
    expect(notBackground(three)).toBeGreaterThan(0.5);
    await renderedPicture(lab.page, 'scene', new URLSearchParams());
  });

  it('adding and removing lights compiles nothing for ours in the frame (a program for a new light set compiles in the background, half a second later)', async () => {
    const before = await frames(lab.page, 1);
    expect(before.ours).toBeGreaterThan(0);
    for (const kind of ['spot light', 'point light', 'directional']) {
      const start = await frames(lab.page, 1);
      await lab.page.getByRole('button', { name: `Add ${kind}` }).click();
      const added = await frames(lab.page, 1);
      expect(added.lights, kind).toBe(before.lights + 1);
      // the first frame after the change draws with a program already compiled (the general one)
      expect(added.ours, `ours right after adding a ${kind}`).toBe(start.ours);
      await lab.page.getByRole('button', { name: `Remove ${kind}` }).click();
      const removed = await frames(lab.page, 1);
      expect(removed.lights, kind).toBe(before.lights);
      expect(removed.ours, `ours after removing a ${kind}: at most the background one for the short-lived set`).toBeLessThanOrEqual(added.ours + 1);
    }
    // three's side compiled new programs for the new light setups: the contrast the page shows.
    expect((await counts(lab.page)).three).toBeGreaterThan(before.three);
    expect(lab.errors).toEqual([]);
    expect(await textOf(lab.page, '.lab-status')).toBe('');
  });
});
