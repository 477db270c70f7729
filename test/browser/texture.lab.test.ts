// The lab's Textures page in a real browser, every picture read once the page has raised its
// rendered signal for that state (never after a fixed wait): its captions say what the hardware
// does, a control draws exactly what the same URL state draws, and a bad file or URL value is
// reported as text while the picture stays exactly as it was.
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';
import { textOf } from './harness/labPage';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/textures', { width: 1280, height: 800 });
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);
const picture = (state: Record<string, string>) => renderedPicture(lab.page, 'textures', new URLSearchParams(state));
/** The canvas as it is now (after the page changed it in place: a control, a file). */
async function canvasNow(): Promise<Picture> {
  await lab.page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const url = await lab.page.evaluate(() => document.querySelector<HTMLCanvasElement>('.lab-viewport canvas')!.toDataURL('image/png'));
  const png = PNG.sync.read(Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
  return { width: png.width, height: png.height, data: new Uint8Array(png.data) };
}
/** Largest channel difference between two pictures, and how many pixels differ at all. */
function difference(a: Picture, b: Picture): { max: number; pixels: number } {
  let max = 0;
  let pixels = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    const d = Math.max(...[0, 1, 2].map((c) => Math.abs(a.data[i + c] - b.data[i + c])));
    max = Math.max(max, d);
    if (d > 0) pixels++;
  }
  return { max, pixels };
}
const BACKGROUND = [0x0b, 0x0d, 0x12];
const deviceMax = async () => Number(/device max anisotropy (\d+)/.exec(await text('.lab-overlay-note'))![1]);

describe('the Textures page', () => {
  it("opens with the lecture's comparison, and its captions say what the sampler does", async () => {
    await picture({});
    expect(await text('.split-label-left')).toBe('no filtering (nearest, no mip-maps)');
    const max = await deviceMax();
    const aniso = max >= 16 ? 'aniso 16' : `aniso ${max} (16 asked; the device's max)`;
    expect(await text('.split-label-right')).toBe(`linearMipmapLinear / linear, ${aniso} · auto level`);
    expect(await text('.lab-overlay-note')).toMatch(/^checkerboard: 512×512, 10 levels · device max anisotropy \d+$/);
    expect(lab.errors).toEqual([]);
  });

  it("anisotropy with a min filter three does not apply it to is said to be unused", async () => {
    await picture({ compare: 'off', 'm.minFilter': 'linearMipmapNearest' });
    expect(await text('.split-label-left')).toBe('linearMipmapNearest / linear, aniso 16 unused (needs …MipmapLinear) · auto level');
  });

  it('the bias slider draws exactly what the same state in the URL draws, and changes the URL', async () => {
    const biased = await picture({ compare: 'off', 'm.bias': '3' });
    const unbiased = await picture({ compare: 'off' });
    const bias = lab.page.locator('.lil-controller', { has: lab.page.locator('.lil-name', { hasText: /^LOD bias/ }) }).locator('input[type=text], input[type=number]').first();
    await bias.fill('3');
    await bias.press('Enter');
    await lab.page.waitForFunction(() => location.hash.includes('m.bias=3'));
    expect(difference(await canvasNow(), biased)).toEqual({ max: 0, pixels: 0 });
    // …and bias 3 is not bias 0.
    expect(difference(biased, unbiased).pixels).toBeGreaterThan(0.08 * (biased.width * biased.height)); // the far floor (the near one stays at level 0)
  });

  it("'no bias' on the left: the same sampler, bias 0, against the right's bias", async () => {
    await picture({ compare: 'no bias', 'm.bias': '1.5' });
    expect(await text('.split-label-left')).toMatch(/^no bias: linearMipmapLinear \/ linear, .* · auto level$/);
    expect(await text('.split-label-right')).toMatch(/· bias \+1\.5$/);
  });

  it('the mip-colour views show the legend, one swatch per level', async () => {
    await picture({ 'm.display': 'mipColors', compare: 'off' });
    expect(await lab.page.locator('.textures-legend').isVisible()).toBe(true);
    expect(await text('.textures-legend')).toBe('mip level0123456789');
  });

  it('a bad file is reported as text and the picture stays exactly as it was', async () => {
    const before = await picture({ compare: 'off' });
    await lab.page.setInputFiles('input[type=file]', { name: '<b>notes</b>.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await lab.page.waitForFunction(() => (document.querySelector('.lab-status')?.textContent ?? '').includes('notes'));
    expect(await text('.lab-status')).toContain('<b>notes</b>.txt: "text/plain" is not a supported image type');
    expect(await lab.page.locator('.lab-status b').count()).toBe(0); // shown as text, never parsed
    await lab.page.setInputFiles('input[type=file]', { name: 'broken.png', mimeType: 'image/png', buffer: Buffer.from('not a png') });
    await lab.page.waitForFunction(() => (document.querySelector('.lab-status')?.textContent ?? '').includes('broken.png'));
    expect(await text('.lab-status')).toContain('broken.png: the browser could not decode it');
    expect(difference(before, await canvasNow())).toEqual({ max: 0, pixels: 0 });
    expect(lab.errors).toEqual([]);
  });

  it('a good file becomes the texture: the floor is its colour (within 1/255), the rest the background but the horizon', async () => {
    const png = new PNG({ width: 8, height: 8 });
    for (let i = 0; i < png.data.length; i += 4) png.data.set([255, 40, 200, 255], i);
    await lab.page.setInputFiles('input[type=file]', { name: 'magenta.png', mimeType: 'image/png', buffer: PNG.sync.write(png) });
    await lab.page.waitForFunction(() => (document.querySelector('.lab-overlay-note')?.textContent ?? '').includes('magenta.png: 8×8'));
    expect(await lab.page.evaluate(() => location.hash)).toContain('image=your+image');
    const img = await canvasNow();
    // One colour filtered by any filter is that colour (sRGB decoded and encoded again: ±1).
    let magenta = 0;
    let other = 0;
    for (let i = 0; i < img.data.length; i += 4) {
      const px = [img.data[i], img.data[i + 1], img.data[i + 2]];
      const near = (c: number[]) => px.every((v, k) => Math.abs(v - c[k]) <= 1);
      if (near([255, 40, 200])) magenta++;
      else if (!near(BACKGROUND)) other++;
    }
    expect(other).toBeLessThanOrEqual(2 * img.width); // the horizon's antialiased edge (MSAA): at most two rows' worth
    expect(magenta / (img.data.length / 4)).toBeGreaterThan(0.5);
  });

  it("bad URL values are reported and the schema's defaults kept", async () => {
    await picture({ compare: 'off', 'm.minFilter': 'trilinear', 'm.anisotropy': '99' });
    const status = await text('.lab-status');
    expect(status).toContain('option "minFilter" got "trilinear"');
    expect(status).toContain('option "anisotropy" got 99');
    // The defaults: the map's own min filter, anisotropy from the map (the checkerboard's: none).
    expect(await text('.split-label-left')).toBe('map / linear, no aniso · auto level');
  });
});
