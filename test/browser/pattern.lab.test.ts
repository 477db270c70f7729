// The lab's Procedural page in a real browser, every picture read once the page has raised its
// rendered signal for that state (never after a fixed wait), and held against what it must be:
// the pattern's own colours, the two renders the split view composes, the sphere's silhouette,
// fwidth's edge for blur 1 px, and the printed error statistics against the heat map's pixels.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';
import { textOf } from './harness/labPage';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;
const W = 960;
const H = 640;

beforeAll(async () => {
  lab = await openLab('#/procedural', { width: W, height: H });
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);
const picture = (state: Record<string, string>) => renderedPicture(lab.page, 'procedural', new URLSearchParams(state));
const rgbAt = (p: Picture, x: number, y: number) => [0, 1, 2].map((c) => p.data[(y * p.width + x) * 4 + c]);
const maxDiff = (a: readonly number[], b: readonly number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));

// The page's colours as 8-bit sRGB: the stripes' (PatternMaterial's defaults) and the background.
const COLOR1 = [0xf2, 0xb2, 0x33];
const COLOR2 = [0x1f, 0x3a, 0x66];
const BACKGROUND = [0x07, 0x08, 0x0b];

/** The worst channel difference of each pixel of `a` from `b`, over columns [x0, x1): max and count above `tol`. */
function compareColumns(a: Picture, b: Picture, x0: number, x1: number, tol: number): { max: number; over: number } {
  let max = 0;
  let over = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = x0; x < x1; x++) {
      const d = maxDiff(rgbAt(a, x, y), rgbAt(b, x, y));
      max = Math.max(max, d);
      if (d > tol) over++;
    }
  }
  return { max, over };
}

describe('the Procedural page', () => {
  it("step() draws nothing but the stripes' two colours and the background (every pixel within 1/255)", async () => {
    const p = await picture({ 'm.antialias': 'none' });
    let worst = 0;
    for (let y = 0; y < p.height; y++) {
      for (let x = 0; x < p.width; x++) {
        const c = rgbAt(p, x, y);
        worst = Math.max(worst, Math.min(maxDiff(c, COLOR1), maxDiff(c, COLOR2), maxDiff(c, BACKGROUND)));
      }
    }
    expect(worst).toBeLessThanOrEqual(1);
    // The plane fills the lower part of the view: the bottom row is all stripes.
    for (let x = 0; x < p.width; x += 7) expect(maxDiff(rgbAt(p, x, p.height - 1), BACKGROUND)).toBeGreaterThan(20);
    expect(lab.errors).toEqual([]);
  });

  it('the split view composes the two renders exactly: left of the divider fwidth, right box (max 0/255), labelled', async () => {
    const fwidth = await picture({ 'm.antialias': 'fwidth' });
    const box = await picture({ 'm.antialias': 'box' });
    const split = await picture({ 'm.antialias': 'fwidth', compare: 'box' });
    expect(await text('.split-label-left')).toMatch(/^fwidth/);
    expect(await text('.split-label-right')).toMatch(/^box/);
    const half = Math.round(split.width / 2);
    // Two columns either side of the divider are left out: the divider is drawn over the canvas, not in it, but rounding may move it a pixel.
    expect(compareColumns(split, fwidth, 0, half - 2, 0)).toEqual({ max: 0, over: 0 });
    expect(compareColumns(split, box, half + 2, split.width, 0)).toEqual({ max: 0, over: 0 });
  });

  it("blur 1 px is fwidth's one-pixel edge on the lecture's square (every pixel within 2/255)", async () => {
    const square = { probe: 'square', 'm.frequency': '8' };
    const fwidth = await picture({ ...square, 'm.antialias': 'fwidth' });
    const blur1 = await picture({ ...square, 'm.antialias': 'blur', blurUnit: 'pixels', blurPixels: '1' });
    // The GPU's derivatives (per 2×2 quad, float) against the page's raycast at the centre: equal up to rounding.
    expect(compareColumns(blur1, fwidth, 0, blur1.width, 2)).toEqual({ max: expect.any(Number), over: 0 });
    const blur3 = await picture({ ...square, 'm.antialias': 'blur', blurUnit: 'pixels', blurPixels: '3' });
    expect(compareColumns(blur3, fwidth, 0, blur3.width, 2).over).toBeGreaterThan(10_000); // and 3 px is not 1 px
  });

  it('the sphere probe: its silhouette is where the camera puts it (background beyond it, exactly; the sphere within)', async () => {
    const p = await picture({ probe: 'sphere', 'm.lit': 'true', 'm.pattern': 'dots' });
    // Sphere r = 0.75 at the origin, camera at (0, 0.3, 2.4) looking at it, vertical fov 40°:
    // the silhouette is a circle of radius tan(asin(r/d)) / tan(20°) · H/2 about the centre.
    const d = Math.hypot(0.3, 2.4);
    const radius = (Math.tan(Math.asin(0.75 / d)) / Math.tan((20 * Math.PI) / 180)) * (p.height / 2);
    let outside = 0;
    let inside = 0;
    let outsideWrong = 0;
    let insideWrong = 0;
    for (let y = 0; y < p.height; y += 2) {
      for (let x = 0; x < p.width; x += 2) {
        const r = Math.hypot(x + 0.5 - p.width / 2, y + 0.5 - p.height / 2);
        const bg = maxDiff(rgbAt(p, x, y), BACKGROUND) === 0;
        if (r > radius + 1.5) {
          outside++;
          if (!bg) outsideWrong++;
        } else if (r < radius - 1.5) {
          inside++;
          if (bg) insideWrong++;
        }
      }
    }
    expect(inside).toBeGreaterThan(1000);
    expect(outside).toBeGreaterThan(1000);
    expect({ outsideWrong, insideWrong }).toEqual({ outsideWrong: 0, insideWrong: 0 });
  });

  it('the error overlay blends over the picture: opacity 0 is the picture (within 1/255), 1 the heat map alone', async () => {
    const state = { 'm.antialias': 'none', zoom: '-3', 'm.frequency': '40' };
    const plain = await picture(state);
    const clear = await picture({ ...state, overlay: 'error', overlayOpacity: '0' });
    expect(compareColumns(clear, plain, 0, plain.width, 1)).toEqual({ max: expect.any(Number), over: 0 });
    const heat = await picture({ ...state, overlay: 'error', overlayOpacity: '1' });
    expect(compareColumns(heat, plain, 0, plain.width, 1).over).toBeGreaterThan(50_000);
    expect(await text('.lab-overlay-note')).toMatch(/ground truth/);
  });

  it('prints the mean and p99 of the very errors the heat map shows', async () => {
    // Aliased stripes in two greys 0.1 apart in linear RGB: every error is below the heat map's
    // top (0.15), so its colours hold the whole error and can be read back.
    const state = { 'm.antialias': 'none', 'm.color1': '808080', 'm.color2': '606060', 'm.frequency': '40', zoom: '-3', overlay: 'error', overlayOpacity: '1' };
    const heat = await picture(state);
    await lab.page.waitForFunction(() => /mean \d/.test(document.querySelector('.procedural-stats')?.textContent ?? ''));
    const printed = /mean ([\d.]+) · p99 ([\d.]+)/.exec(await text('.procedural-stats'));
    expect(printed).not.toBeNull();
    const [mean, p99] = [Number(printed![1]), Number(printed![2])];
    // The heat map's ramp, as the legend states it (black, #57106e, #ed6925, #fcf7a3 at 0, ⅓, 0.7, 1),
    // read back pixel by pixel into an error: the nearest of 2048 ramp colours.
    const stops: [number, number[]][] = [[0, [0, 0, 0]], [0.33, [0.34, 0.06, 0.43]], [0.7, [0.93, 0.41, 0.13]], [1, [0.99, 0.97, 0.64]]];
    const ss = (a: number, b: number, x: number) => { const t = Math.min(1, Math.max(0, (x - a) / (b - a))); return t * t * (3 - 2 * t); };
    const ramp = Array.from({ length: 2048 }, (_, i) => {
      const t = i / 2047;
      let c = stops[0][1];
      for (let k = 1; k < stops.length; k++) c = c.map((v, j) => v + (stops[k][1][j] - v) * ss(stops[k - 1][0], stops[k][0], t));
      return { e: t * 0.15, rgb: c.map((v) => v * 255) };
    });
    const decoded = new Map<string, number>(); // per distinct colour
    const decode = (c: number[]) => {
      let best = Infinity;
      let e = 0;
      for (const r of ramp) {
        const dist = (c[0] - r.rgb[0]) ** 2 + (c[1] - r.rgb[1]) ** 2 + (c[2] - r.rgb[2]) ** 2;
        if (dist < best) [best, e] = [dist, r.e];
      }
      return e;
    };
    const errors: number[] = [];
    for (let y = 0; y < heat.height; y++) {
      for (let x = 0; x < heat.width; x++) {
        const c = rgbAt(heat, x, y);
        if (maxDiff(c, BACKGROUND) === 0) continue; // off the probe: the scene's background
        const key = c.join();
        if (!decoded.has(key)) decoded.set(key, decode(c));
        errors.push(decoded.get(key)!);
      }
    }
    errors.sort((a, b) => a - b);
    const decodedMean = errors.reduce((s, v) => s + v, 0) / errors.length;
    const decodedP99 = errors[Math.ceil(0.99 * errors.length) - 1];
    expect(p99).toBeLessThan(0.15); // nothing clamped by the scale, so the colours hold the whole error
    // 8-bit colours of a ramp that is flat near 0: the read-back error is good to about 0.002.
    expect(Math.abs(decodedMean - mean)).toBeLessThan(0.002);
    expect(Math.abs(decodedP99 - p99)).toBeLessThan(0.003);
    expect(mean).toBeGreaterThan(0.005);
  });

  it('a bad URL value is reported as text and the defaults are kept', async () => {
    await picture({ 'm.frequency': '-2', 'm.pattern': '<img src=x>', zoom: '99', bogus: '1' });
    const status = await text('.lab-status');
    expect(status).toContain('option "frequency" got -2');
    expect(status).toContain('option "zoom" got 99');
    expect(status).toContain('unknown setting "bogus"');
    expect(status).toContain('<img src=x>');
    expect(await lab.page.locator('.lab-status img').count()).toBe(0);
    expect(await text('.lab-overlay-note')).toMatch(/^stripes · 10\.00 periods/);
  });

  it('the wheel and the zoom control are one value: a notch out is zoom −0.25 in the control, the URL and the caption', async () => {
    await picture({ 'm.antialias': 'box' });
    const canvas = lab.page.locator('.lab-viewport canvas');
    await canvas.hover();
    await lab.page.mouse.wheel(0, 100);
    await lab.page.waitForFunction(() => location.hash.includes('zoom=-0.25'));
    expect(await text('.lab-overlay-note')).toMatch(/zoom -0\.25/);
    const zoomBox = lab.page.locator('.lil-controller', { has: lab.page.locator('.lil-name', { hasText: /^zoom/ }) }).locator('input[type=text], input[type=number]').first();
    expect(Number(await zoomBox.inputValue())).toBe(-0.25);
  });

  it('orbit stops above the plane: dragged far downwards, the bottom of the view is still the plane', async () => {
    await picture({ 'm.antialias': 'none' });
    const box = (await lab.page.locator('.lab-viewport canvas').boundingBox())!;
    await lab.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await lab.page.mouse.down();
    for (let i = 1; i <= 10; i++) await lab.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2 - i * 60);
    await lab.page.mouse.up();
    await lab.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const p = await lab.page.evaluate(() => {
      const c = document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!;
      const g = document.createElement('canvas');
      [g.width, g.height] = [c.width, c.height];
      const x = g.getContext('2d')!;
      x.drawImage(c, 0, 0);
      return Array.from(x.getImageData(0, c.height - 1, c.width, 1).data);
    });
    let stripes = 0;
    for (let i = 0; i < p.length; i += 4) if (Math.min(maxDiff(p.slice(i, i + 3), COLOR1), maxDiff(p.slice(i, i + 3), COLOR2)) <= 1) stripes++;
    expect(stripes / (p.length / 4)).toBe(1);
    expect(lab.errors).toEqual([]);
  });
});
