// The lab's Textures page in a real browser: it draws, its controls and presets change the
// picture and the URL, and a bad file or URL value is reported as text while it keeps working.
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { canvasPixels, gotoHash, litFraction as litAbove, meanDiff, textOf } from './harness/labPage';
import { presets } from '../../src/lab/pages/textures/presets';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/textures');
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);
const viewportPixels = () => canvasPixels(lab.page, 500);
const litFraction = (p: PNG) => litAbove(p, 90);
const goto = (hash: string) => gotoHash(lab.page, hash, 600);

describe('the Textures page', () => {
  it("draws the plane with the lecture's comparison: no filtering | filtering", async () => {
    const img = await viewportPixels();
    expect(litFraction(img)).toBeGreaterThan(0.2);
    expect(await text('.split-label-left')).toMatch(/no filtering/);
    expect(await text('.split-label-right')).toMatch(/linearMipmapLinear/);
    expect(lab.errors).toEqual([]);
  });

  it('the bias slider changes the picture and the URL', async () => {
    await goto('#/textures?compare=off');
    const before = await viewportPixels();
    const bias = lab.page.locator('.lil-controller', { has: lab.page.locator('.lil-name', { hasText: /^bias$/ }) }).locator('input[type=text]');
    await bias.fill('3');
    await bias.press('Enter');
    const after = await viewportPixels();
    expect(meanDiff(before, after)).toBeGreaterThan(1);
    expect(await lab.page.evaluate(() => location.hash)).toContain('m.bias=3');
  });

  it('every preset mounts and draws without errors', async () => {
    for (const p of presets) {
      await goto(`#/textures?${new URLSearchParams({ demo: p.id, ...p.state })}`);
      expect(litFraction(await viewportPixels()), p.id).toBeGreaterThan(0.05);
      expect(await text('.lab-status'), p.id).not.toMatch(/got|unknown/);
    }
    expect(lab.errors).toEqual([]);
  });

  it('the mip-colour views show the legend', async () => {
    await goto('#/textures?m.display=mipColors&compare=off');
    expect(await lab.page.locator('.textures-legend').isVisible()).toBe(true);
    expect(await text('.textures-legend')).toMatch(/mip level\s*0123456789/);
  });

  it('a bad file is reported as text and the page keeps its image', async () => {
    await goto('#/textures?compare=off');
    const before = await viewportPixels();
    await lab.page.setInputFiles('input[type=file]', { name: '<b>notes</b>.txt', mimeType: 'text/plain', buffer: Buffer.from('hello') });
    await lab.page.waitForTimeout(300);
    expect(await text('.lab-status')).toContain('<b>notes</b>.txt: "text/plain" is not a supported image type');
    expect(await lab.page.locator('.lab-status b').count()).toBe(0); // shown as text, never parsed
    await lab.page.setInputFiles('input[type=file]', { name: 'broken.png', mimeType: 'image/png', buffer: Buffer.from('not a png') });
    await lab.page.waitForTimeout(500);
    expect(await text('.lab-status')).toContain('broken.png: the browser could not decode it');
    expect(meanDiff(before, await viewportPixels())).toBeLessThan(1);
    expect(lab.errors).toEqual([]);
  });

  it('a good file becomes the texture', async () => {
    const png = new PNG({ width: 8, height: 8 });
    for (let i = 0; i < png.data.length; i += 4) png.data.set([255, 40, 200, 255], i);
    await lab.page.setInputFiles('input[type=file]', { name: 'magenta.png', mimeType: 'image/png', buffer: PNG.sync.write(png) });
    await lab.page.waitForTimeout(800);
    expect(await lab.page.evaluate(() => location.hash)).toContain('image=your+image');
    expect(await text('.lab-overlay-note')).toContain('magenta.png: 8×8');
    const img = await viewportPixels();
    let magenta = 0;
    for (let i = 0; i < img.data.length; i += 4) if (img.data[i] > 200 && img.data[i + 1] < 90 && img.data[i + 2] > 150) magenta++;
    expect(magenta / (img.data.length / 4)).toBeGreaterThan(0.2);
  });

  it('bad URL values are reported and the defaults kept', async () => {
    await goto('#/textures?m.minFilter=trilinear&m.anisotropy=99');
    const status = await text('.lab-status');
    expect(status).toContain('option "minFilter" got "trilinear"');
    expect(status).toContain('option "anisotropy" got 99');
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.2);
  });
});
