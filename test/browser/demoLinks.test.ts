// A demo link alone shows its demo, on every page: `#/<page>?demo=<id>` draws what the same
// demo with its state written out in full draws, and says so (the demo's title, no problem
// reported). Pages and demos are found as the lab finds them (src/lab/pages/<id>/presets.ts).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Preset } from '../../src/lab/core/page';
import { openLab } from './harness/page';
import { renderedPicture, type Picture } from './harness/demoClaims';
import { textOf } from './harness/labPage';

const modules = import.meta.glob<{ presets: Preset[] }>('../../src/lab/pages/*/presets.ts', { eager: true });
const pages = Object.entries(modules).map(([path, m]) => ({ id: /pages\/([^/]+)\/presets\.ts$/.exec(path)![1], presets: m.presets }));

let lab: Awaited<ReturnType<typeof openLab>>;
beforeAll(async () => {
  lab = await openLab('#/', { width: 1100, height: 720 });
});
afterAll(async () => lab?.close());

/** The largest channel difference between two pictures of one size, /255. */
function worst(a: Picture, b: Picture): number {
  expect([a.width, a.height]).toEqual([b.width, b.height]);
  let max = 0;
  for (let i = 0; i < a.data.length; i += 4) for (let c = 0; c < 3; c++) max = Math.max(max, Math.abs(a.data[i + c] - b.data[i + c]));
  return max;
}

describe('a demo link alone applies its demo', () => {
  it('every page with demos is covered', () => {
    expect(pages.length).toBeGreaterThanOrEqual(6);
    for (const p of pages) expect(p.presets.length, p.id).toBeGreaterThan(0);
  });

  // The demo furthest from the page's defaults (most state entries) shows the most if it were not applied.
  for (const { id, presets } of pages) {
    const demo = [...presets].sort((a, b) => Object.keys(b.state).length - Object.keys(a.state).length)[0];
    it(`${id}: #/${id}?demo=${demo.id} draws the demo's own state (max ≤ 2/255)`, async () => {
      const alone = await renderedPicture(lab.page, id, new URLSearchParams({ demo: demo.id }));
      expect(await textOf(lab.page, '.lab-intro')).toContain(demo.title);
      expect(await lab.page.locator('.lab-status .lab-status-error').allTextContents()).toEqual([]);
      const written = await renderedPicture(lab.page, id, new URLSearchParams({ demo: demo.id, ...demo.state }));
      expect(worst(alone, written)).toBeLessThanOrEqual(2);
      // and it is not the page's default picture, or the link would prove nothing
      // (a picture of another size — the page's own text is longer or shorter — differs already)
      const plain = await renderedPicture(lab.page, id, new URLSearchParams());
      const sameSize = plain.width === alone.width && plain.height === alone.height;
      expect(sameSize ? worst(alone, plain) : Infinity, `${id}/${demo.id} looks like the page's defaults`).toBeGreaterThan(8);
    });
  }
});
