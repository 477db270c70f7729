import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';
import { textOf } from './harness/labPage';
import { decodeSrgb, srgb8 } from '../shared/srgb';
import { presets } from '../../src/lab/pages/lighting/presets';
import { PHONG_MODEL_SCHEMA } from '../../src/index';

// The Lighting page, read off its canvas once it signals a drawn frame (its rendered signal
// after a mount; two animation frames after a change that does not remount) — never after a
// fixed delay. Pictures are compared with the model written out here, pixel by pixel, in /255.

type Lab = Awaited<ReturnType<typeof openLab>>;
type RGB = readonly [number, number, number];
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/lighting', { width: 1100, height: 720 });
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);

/** The canvas's drawing buffer now (preserveDrawingBuffer: the last frame drawn). */
async function canvasPicture(page: Page): Promise<Picture> {
  const { PNG } = await import('pngjs');
  const url = await page.evaluate(() => document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!.toDataURL('image/png'));
  const png = PNG.sync.read(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}

/** Resolves after two more animation frames: the page's loop has drawn at least once since. */
const nextFrames = (page: Page) => page.evaluate(() => new Promise<void>((r) => requestAnimationFrame(() => requestAnimationFrame(() => r()))));

const pixel = (p: Picture, fx: number, fy: number): RGB => {
  const o = (Math.floor(fy * p.height) * p.width + Math.floor(fx * p.width)) * 4;
  return [p.data[o], p.data[o + 1], p.data[o + 2]];
};
const off = (a: RGB, b: RGB) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));
const linear = (hex: string): RGB => [0, 2, 4].map((i) => decodeSrgb(parseInt(hex.slice(i, i + 2), 16) / 255)) as unknown as RGB;

// The page's default: c_d = c8743a, c_s = white, p = 40, l_a = 1a1a26, the directional light
// towards (3, 4, 5), intensity 1, camera on +z. At the sphere's middle n = e = (0, 0, 1):
// n·l = 5/√50, and h halves the 45° between l and e: n·h = cos 22.5°.
const NL = 5 / Math.sqrt(50);
const NH = Math.cos(Math.PI / 8);
const LA = linear('1a1a26');

/** The lecture's model there: c_a l_a + (n·l) c_d + (n·h)^p c_s (c_a = c_d). */
const classicMiddle = (diffuse: string, p = 40): RGB => {
  const cd = linear(diffuse);
  return srgb8(cd.map((c, i) => c * LA[i] + NL * c + Math.pow(NH, p)) as unknown as RGB);
};

/**
 * MeshPhongMaterial there, its lights × π (the page's compensation): l_a c_d + (n·l) c_d +
 * (n·l) F G D c_s with three's BlinnPhong: F = 1 (white c_s), G = 1/4, D = (p/2 + 1)(n·h)^p / π, the π undone.
 */
const threeMiddle = (diffuse: string, p = 40): RGB => {
  const cd = linear(diffuse);
  return srgb8(cd.map((c, i) => c * LA[i] + NL * c + NL * 0.25 * (p / 2 + 1) * Math.pow(NH, p)) as unknown as RGB);
};

describe('the Lighting page', () => {
  it("draws ours and three's MeshPhongMaterial side by side on the sphere, each by its own model (≤ 2/255 at the middles)", async () => {
    const pic = await renderedPicture(lab.page, 'lighting', new URLSearchParams());
    expect(off(pixel(pic, 0.25, 0.5), classicMiddle('c8743a')), `ours ${pixel(pic, 0.25, 0.5)} vs ${classicMiddle('c8743a')}`).toBeLessThanOrEqual(2);
    expect(off(pixel(pic, 0.75, 0.5), threeMiddle('c8743a')), `three ${pixel(pic, 0.75, 0.5)} vs ${threeMiddle('c8743a')}`).toBeLessThanOrEqual(2);
    expect(await text('.split-label-left')).toMatch(/PhongModelMaterial/);
    expect(await text('.split-label-right')).toMatch(/MeshPhongMaterial/);
    expect(lab.errors).toEqual([]);
  });

  it('a control changes the picture as the model says, and the URL', async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams());
    const diffuse = lab.page.locator('.lil-controller[data-option="diffuse"] input[type=text]');
    await diffuse.fill('#2040ff');
    await diffuse.press('Enter');
    await nextFrames(lab.page);
    const pic = await canvasPicture(lab.page);
    expect(off(pixel(pic, 0.25, 0.5), classicMiddle('2040ff'))).toBeLessThanOrEqual(2);
    expect(off(pixel(pic, 0.75, 0.5), threeMiddle('2040ff'))).toBeLessThanOrEqual(2);
    expect(await lab.page.evaluate(() => location.hash)).toContain('m.diffuse=2040ff');
  });

  it("a bad URL value is reported as text, and the page draws the default's model", async () => {
    const bad = await renderedPicture(lab.page, 'lighting', new URLSearchParams({ 'm.shininess': '-4', 'm.specularModel': '<img src=x>', nonsense: '1' }));
    const status = await text('.lab-status');
    expect(status).toContain('option "shininess" got -4');
    expect(status).toContain('unknown setting "nonsense"');
    // The would-be markup is shown as text, never parsed.
    expect(await lab.page.locator('.lab-status img').count()).toBe(0);
    expect(status).toContain('<img src=x>');
    // The status line takes room from the view, so the picture is compared with the model, not with the
    // default's picture: shininess kept at the schema's default, as the status line says.
    const p = PHONG_MODEL_SCHEMA.shininess.default;
    expect(status).toContain(`kept the default`);
    expect(off(pixel(bad, 0.25, 0.5), classicMiddle('c8743a', p))).toBeLessThanOrEqual(2);
    expect(off(pixel(bad, 0.75, 0.5), threeMiddle('c8743a', p))).toBeLessThanOrEqual(2);
  });

  it('has no dead or duplicate control: vertex colours come from "colour from" (colorSource) only', async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams());
    expect(await lab.page.locator('.lil-controller[data-option="vertexColors"]').count()).toBe(0);
    expect(await lab.page.locator('.lil-controller[data-option="colorSource"]').count()).toBe(1);
    // Each control says a different thing (the material's ambient c_a and the light's l_a share an API name, not a label).
    const labels = await lab.page.locator('.lil-controller[data-option] .lil-name').evaluateAll((els) => els.map((e) => `${e.closest('.lil-gui')?.querySelector('.lil-title')?.textContent}/${e.textContent}`));
    expect(labels.length).toBeGreaterThan(30);
    expect(labels.filter((l, i) => labels.indexOf(l) !== i), 'duplicate controls').toEqual([]);
  });

  it("names controls in the lecture's words, with the symbol, and the API name in the tooltip", async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams());
    const light = lab.page.locator('.lil-controller[data-option="ambient"]', { has: lab.page.locator('.lil-name', { hasText: 'ambient light' }) });
    expect(await light.locator('.lil-name').textContent()).toBe('ambient light la'); // l with a subscript a
    expect(await light.locator('.lil-name sub').textContent()).toBe('a');
    expect(await light.getAttribute('title')).toMatch(/^ambient — AmbientLight colour/);
    expect(await lab.page.locator('.lil-controller[data-option="point.x"] .lil-name').textContent()).toBe('light position x');
    expect(await lab.page.locator('.lil-controller[data-option="fixedLight"] .lil-name').textContent()).toBe("the shader's own light");
  });

  it('every lecture demo mounts from the menu with its title and no problem reported', async () => {
    for (const p of presets) {
      await lab.page.evaluate(() => delete document.body.dataset.rendered);
      await lab.page.selectOption('.lab-preset select', p.id);
      await lab.page.waitForFunction(() => document.body.dataset.rendered === 'lighting', null, { timeout: 150_000 });
      expect(await text('.lab-status'), p.id).toBe('');
      expect(await text('.lab-intro p'), p.id).toContain(p.title);
    }
    expect(lab.errors).toEqual([]);
  });

  it('lays out at a phone-sized window too, drawing the same model at the sphere\'s middle', async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams({ compare: 'off' }));
    await lab.page.setViewportSize({ width: 420, height: 760 });
    // Resized: the drawing buffer follows the canvas's box, then a frame is drawn at that size.
    await lab.page.waitForFunction(() => {
      const c = document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!;
      return c.width === Math.round(c.clientWidth * Math.min(devicePixelRatio, 2));
    });
    await nextFrames(lab.page);
    const box = await lab.page.locator('.lab-viewport canvas').boundingBox();
    expect(box!.width).toBeGreaterThan(300);
    expect(box!.height).toBeGreaterThan(200);
    const pic = await canvasPicture(lab.page);
    expect(off(pixel(pic, 0.5, 0.5), classicMiddle('c8743a'))).toBeLessThanOrEqual(2);
    await lab.page.setViewportSize({ width: 1100, height: 720 });
  });
});
