import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openLab } from './harness/page';
import { canvasPixels, litFraction, meanDiff, textOf } from './harness/labPage';
import { presets } from '../../src/lab/pages/lighting/presets';

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/lighting');
});
afterAll(async () => lab?.close());

const text = (selector: string) => textOf(lab.page, selector);
const viewportPixels = () => canvasPixels(lab.page, 400);

describe('the Lighting page', () => {
  it('draws the probe and both halves of the comparison', async () => {
    const img = await viewportPixels();
    expect(litFraction(img)).toBeGreaterThan(0.1);
    expect(await text('.split-label-left')).toMatch(/PhongModelMaterial/);
    expect(await text('.split-label-right')).toMatch(/MeshPhongMaterial/);
    expect(lab.errors).toEqual([]);
  });

  it('a control changes the picture and the URL', async () => {
    const before = await viewportPixels();
    const diffuse = lab.page.locator('.lil-controller', { has: lab.page.locator('.lil-name', { hasText: /^diffuse$/ }) }).locator('input[type=text]');
    await diffuse.fill('#2040ff');
    await diffuse.press('Enter');
    const after = await viewportPixels();
    expect(meanDiff(before, after)).toBeGreaterThan(3);
    expect(await lab.page.evaluate(() => location.hash)).toContain('m.diffuse=2040ff');
  });

  it('a bad URL value is reported as text and the page keeps rendering the default', async () => {
    await lab.page.evaluate(() => (location.hash = '#/lighting?m.shininess=-4&m.specularModel=%3Cimg%20src%3Dx%3E&nonsense=1'));
    await lab.page.waitForTimeout(300);
    const status = await text('.lab-status');
    expect(status).toContain('option "shininess" got -4');
    expect(status).toContain('unknown setting "nonsense"');
    // The would-be markup is shown as text, never parsed.
    expect(await lab.page.locator('.lab-status img').count()).toBe(0);
    expect(status).toContain('<img src=x>');
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.1);
  });

  it('every lecture demo (preset) loads without an error', async () => {
    for (const p of presets) {
      await lab.page.selectOption('.lab-preset select', p.id);
      await lab.page.waitForTimeout(150);
      expect(await text('.lab-status'), p.id).toBe('');
      expect(await text('.lab-intro p')).toContain(p.title);
    }
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.05);
    expect(lab.errors).toEqual([]);
  });

  it('lays out at a small window size too', async () => {
    await lab.page.setViewportSize({ width: 420, height: 760 });
    await lab.page.waitForTimeout(300);
    const box = await lab.page.locator('.lab-viewport canvas').boundingBox();
    expect(box!.width).toBeGreaterThan(300);
    expect(box!.height).toBeGreaterThan(200);
    expect(litFraction(await viewportPixels())).toBeGreaterThan(0.05);
  });
});
