import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { PNG } from 'pngjs';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';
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

/** Fraction of a column range's pixels that are not the page's background (0x0c0f14). */
function notBackground(img: PNG, x0: number, x1: number): number {
  let n = 0;
  let all = 0;
  for (let y = 0; y < img.height; y++) {
    for (let x = x0; x < x1; x++) {
      const i = (y * img.width + x) * 4;
      const d = Math.max(Math.abs(img.data[i] - 12), Math.abs(img.data[i + 1] - 15), Math.abs(img.data[i + 2] - 20));
      if (d > 16) n++;
      all++;
    }
  }
  return n / all;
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

  it('draws something on both halves of the split', async () => {
    await frames(lab.page, 1);
    const img = PNG.sync.read(await lab.page.locator('.lab-viewport canvas').screenshot());
    const mid = Math.round(img.width / 2);
    // The halves show different parts of the scene (one camera, split by a scissor), so they
    // are not compared with each other here: only that each draws the scene.
    expect(notBackground(img, 0, mid - 6)).toBeGreaterThan(0.3);
    expect(notBackground(img, mid + 6, img.width)).toBeGreaterThan(0.3);
  });

  it('adding and removing lights leaves our program count unchanged', async () => {
    const before = await frames(lab.page, 1);
    expect(before.ours).toBeGreaterThan(0);
    for (const kind of ['spot light', 'point light', 'directional']) {
      await lab.page.getByRole('button', { name: `Add ${kind}` }).click();
      const added = await frames(lab.page, 1);
      expect(added.lights, kind).toBe(before.lights + 1);
      expect(added.ours, `ours after adding a ${kind}`).toBe(before.ours);
      await lab.page.getByRole('button', { name: `Remove ${kind}` }).click();
      const removed = await frames(lab.page, 1);
      expect(removed.lights, kind).toBe(before.lights);
      expect(removed.ours, `ours after removing a ${kind}`).toBe(before.ours);
    }
    // three's side compiled new programs for the new light setups: the contrast the page shows.
    expect((await counts(lab.page)).three).toBeGreaterThan(before.three);
    expect(lab.errors).toEqual([]);
    expect(await textOf(lab.page, '.lab-status')).toBe('');
  });
});
