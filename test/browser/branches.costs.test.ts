// The Branches page's cost table: beside the picture (never over it), each way's cost the median
// of interleaved rounds with the middle half of the rounds beside it, and a verdict — the
// lecture's orderings of the ways — that holds over three measurements in a row.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright-core';
import { openTab, type LabTab } from './robustLab';
import { VERDICT_ORDER } from '../../src/lab/pages/branches/timing';

const RUNS = 3;
let tab: LabTab;
beforeAll(async () => {
  tab = await openTab('#/branches', { width: 1280, height: 800 });
  await tab.page.waitForFunction(() => document.body.dataset.measured === 'branches', null, { timeout: 180_000 });
});
afterAll(async () => tab?.close());

const box = async (page: Page, selector: string) => {
  const b = await page.locator(selector).boundingBox();
  expect(b, selector).not.toBeNull();
  return b!;
};

describe('the Branches page cost table', () => {
  it('sits beside the picture: the two do not overlap, and both are on screen', async () => {
    const { page } = tab;
    const canvas = await box(page, '.lab-viewport canvas.lab-canvas');
    const table = await box(page, '.branches-costs');
    const overlapX = Math.min(canvas.x + canvas.width, table.x + table.width) - Math.max(canvas.x, table.x);
    const overlapY = Math.min(canvas.y + canvas.height, table.y + table.height) - Math.max(canvas.y, table.y);
    expect(overlapX <= 0 || overlapY <= 0, `canvas ${JSON.stringify(canvas)} and table ${JSON.stringify(table)} overlap`).toBe(true);
    expect(canvas.width).toBeGreaterThan(300);
    const viewport = page.viewportSize()!;
    expect(table.x + table.width).toBeLessThanOrEqual(viewport.width + 0.5);
  });

  it(`shows each way's median with its spread, and its verdict holds over ${RUNS} measurements`, async () => {
    const { page } = tab;
    for (let run = 0; run < RUNS; run++) {
      if (run > 0) {
        await page.evaluate(() => delete document.body.dataset.measured);
        await page.getByRole('button', { name: 'Measure again' }).click();
        await page.waitForFunction(() => document.body.dataset.measured === 'branches', null, { timeout: 180_000 });
      }
      const cells = await page.locator('.branches-costs tr td:nth-child(3)').allTextContents();
      expect(cells.length).toBe(5);
      for (const c of cells) expect(c, `run ${run + 1}`).toMatch(/^\d+\.\d\d× \(\d+\.\d\d–\d+\.\d\d\)$/);
      const ratios = (await page.locator('.branches-costs tr[data-ratio]').evaluateAll((rows) => rows.map((r) => Number((r as HTMLElement).dataset.ratio))));
      expect(ratios[1]).toBe(1); // the big path against itself, round by round
      for (const v of VERDICT_ORDER) expect(ratios[v.cheaper], `run ${run + 1}: ${v.why} (${ratios.map((r) => r.toFixed(2)).join(', ')})`).toBeLessThan(ratios[v.dearer]);
      expect(await page.locator('.branches-verdict li[data-holds="true"]').count(), `run ${run + 1}: every ordering holds`).toBe(VERDICT_ORDER.length);
    }
    expect(tab.errors).toEqual([]);
  });
});
