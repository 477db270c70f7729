// axe-core on every lab page, at desktop and at phone width: no serious or critical
// violations. The pages are found as a student finds them, from the navigation's links,
// and each is checked once it has drawn (its rendered signal).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import type { Page } from 'playwright-core';
import { openLab } from './harness/page';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');

interface Violation {
  id: string;
  impact: string | null;
  help: string;
  nodes: { target: unknown[]; failureSummary?: string }[];
}

async function seriousViolations(page: Page): Promise<Violation[]> {
  if (!(await page.evaluate(() => 'axe' in window))) await page.addScriptTag({ content: AXE });
  const violations = await page.evaluate(async () => {
    const axe = (window as unknown as { axe: { run(ctx: Document, opts: object): Promise<{ violations: Violation[] }> } }).axe;
    return (await axe.run(document, { resultTypes: ['violations'] })).violations;
  });
  return violations.filter((v) => v.impact === 'serious' || v.impact === 'critical');
}

const list = (vs: Violation[]) =>
  vs.map((v) => `${v.id} (${v.impact}): ${v.help}\n${v.nodes.map((n) => `    ${JSON.stringify(n.target)}${n.failureSummary ? ` — ${n.failureSummary.replace(/\s+/g, ' ')}` : ''}`).join('\n')}`).join('\n');

for (const [size, viewport] of Object.entries({ desktop: { width: 1280, height: 800 }, phone: { width: 390, height: 844 } })) {
  describe(`accessibility at ${size} size (${viewport.width} × ${viewport.height})`, () => {
    let lab: Awaited<ReturnType<typeof openLab>>;
    let ids: string[] = [];
    beforeAll(async () => {
      lab = await openLab('#/', viewport);
      ids = await lab.page.$$eval('.lab-nav a', (links) => links.map((a) => (a as HTMLAnchorElement).hash.replace(/^#\//, '')));
    });
    afterAll(async () => lab?.close());

    it('the navigation lists the pages', () => {
      expect(ids.length).toBeGreaterThanOrEqual(4);
    });

    it('every page has no serious or critical axe-core violations', async () => {
      const found: string[] = [];
      for (const id of ids) {
        await lab.page.evaluate((h) => {
          delete document.body.dataset.rendered;
          location.hash = h;
        }, `#/${id}`);
        await lab.page.waitForFunction((pid) => document.body.dataset.rendered === pid, id, { timeout: 120_000 }).catch(() => {
          throw new Error(`page "${id}" raised no rendered signal (document.body.dataset.rendered = "${id}")`);
        });
        // The panel folds away at phone width: check it open too.
        if (size === 'phone') await lab.page.locator('.lab-panel-toggle[aria-expanded=false]').click();
        const vs = await seriousViolations(lab.page);
        if (vs.length) found.push(`#/${id}:\n${list(vs)}`);
        if (size === 'phone') await lab.page.locator('.lab-panel-toggle').click();
      }
      expect(found, found.join('\n\n')).toEqual([]);
    });
  });
}
