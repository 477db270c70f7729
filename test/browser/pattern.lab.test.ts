// The lab's Procedural page in a real browser: it draws, compares, overlays the error, loads every
// lecture demo, and reports bad URL values as text while keeping the defaults.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { canvasPixels, gotoHash, litFraction, textOf } from './harness/labPage';
import { presets } from '../../src/lab/pages/procedural/presets';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/procedural', { width: 960, height: 640 });
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);
const viewportPixels = (wait = 500) => canvasPixels(lab.page, wait);
const go = (hash: string) => gotoHash(lab.page, hash, 300);

describe('the Procedural page', () => {
  it('draws the plane probe', async () => {
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.2);
    expect(lab.errors).toEqual([]);
  });

  it('splits two modes side by side, labelled', async () => {
    await go('#/procedural?m.antialias=fwidth&compare=box');
    expect(await text('.split-label-left')).toBe('fwidth');
    expect(await text('.split-label-right')).toBe('box');
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.2);
  });

  it('the error overlay is a heatmap: the minified far plane is bright for fwidth, dark for box', async () => {
    await go('#/procedural?m.antialias=fwidth&compare=box&overlay=error&zoom=-3&m.frequency=40');
    const img = await viewportPixels(4000); // the ground truth is 256 samples per pixel on a CPU
    const band = (x0: number, x1: number) => {
      // mean brightness of the heatmap over the plane's half: black is no error
      let sum = 0, n = 0;
      for (let y = 0; y < img.height; y++) {
        for (let x = Math.floor(img.width * x0); x < Math.floor(img.width * x1); x++) {
          const o = (y * img.width + x) * 4;
          sum += img.data[o] + img.data[o + 1] + img.data[o + 2];
          n++;
        }
      }
      return sum / n / 3;
    };
    const fwidthSide = band(0.05, 0.45);
    const boxSide = band(0.55, 0.95);
    const background = 0.03 * 255; // the heatmap's 'not on the probe' grey
    expect(fwidthSide - background).toBeGreaterThan(2.5 * (boxSide - background));
    expect(await text('.lab-overlay-note')).toMatch(/ground truth/);
  });

  it('a bad URL value is reported as text and the defaults are kept', async () => {
    await go('#/procedural?m.frequency=-2&m.pattern=%3Cimg%20src%3Dx%3E&zoom=99&bogus=1');
    const status = await text('.lab-status');
    expect(status).toContain('option "frequency" got -2');
    expect(status).toContain('option "zoom" got 99');
    expect(status).toContain('unknown setting "bogus"');
    expect(status).toContain('<img src=x>');
    expect(await lab.page.locator('.lab-status img').count()).toBe(0);
    expect(await text('.lab-overlay-note')).toMatch(/^stripes · 10\.00 periods/);
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.2);
  });

  it('every lecture demo loads without an error', async () => {
    for (const p of presets) {
      await lab.page.selectOption('.lab-preset select', p.id);
      await lab.page.waitForTimeout(200);
      expect(await text('.lab-status'), p.id).toBe('');
      expect(await text('.lab-intro p')).toContain(p.title);
    }
    expect(lab.errors).toEqual([]);
  });

  it('the sphere probe, lit', async () => {
    await go('#/procedural?probe=sphere&m.lit=true&m.pattern=dots');
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.1);
    expect(lab.errors).toEqual([]);
  });
});
