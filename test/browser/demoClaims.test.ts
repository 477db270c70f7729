// Every demo must show what its text says: each preset of every lab page carries a claim — a
// measurable check on the page's own rendering (src/lab/core/page.ts, DemoClaim) — and here
// the lab is opened at the demo (and at the other states the claim compares it with), the
// canvas read once the page signals it has drawn that state, and the claim evaluated.
// A demo whose claim fails does not ship.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Preset } from '../../src/lab/core/page';
import { openLab } from './harness/page';
import { checkClaim, renderedPicture } from './harness/demoClaims';
import { textOf } from './harness/labPage';

// Every page's demos, found as the lab finds its pages (src/lab/pages/<id>/).
const modules = import.meta.glob<{ presets: Preset[] }>('../../src/lab/pages/*/presets.ts', { eager: true });
const pages = Object.entries(modules).map(([path, m]) => ({ id: /pages\/([^/]+)\/presets\.ts$/.exec(path)![1], presets: m.presets }));

// Pages whose demos do not state claims yet: listed as to-dos, not silently passed (none now).
const WITHOUT_CLAIMS = new Set<string>([]);

type Lab = Awaited<ReturnType<typeof openLab>>;
let lab: Lab;

beforeAll(async () => {
  lab = await openLab('#/', { width: 1100, height: 720 });
});
afterAll(async () => lab?.close());

const results: string[] = [];
afterAll(() => console.log(`demo claims:\n${results.join('\n')}`));

for (const { id, presets } of pages) {
  describe(`${id} demos`, () => {
    for (const preset of presets) {
      if (WITHOUT_CLAIMS.has(id) && !preset.claim) {
        it.todo(`${preset.id}: state its claim`);
        continue;
      }
      it(`${preset.id}: ${preset.claim?.kind ?? 'no claim'}`, async () => {
        expect(preset.claim, `${id}/${preset.id} states no claim`).toBeDefined();
        const verdict = await checkClaim(lab.page, id, preset, presets);
        results.push(`${verdict.pass ? 'pass' : 'FAIL'} ${id}/${preset.id} (${preset.claim!.kind}): ${verdict.measured}`);
        expect(verdict.pass, `${id}/${preset.id}: ${verdict.measured}`).toBe(true);
        expect(lab.errors, `${id}/${preset.id}: page errors`).toEqual([]);
        expect(await lab.page.locator('.lab-status').textContent(), `${id}/${preset.id}: status line`).toBe('');
      });
    }
  });
}

// The text that goes with the pictures: the Lighting page says what differs between the halves.
describe('the Lighting page says what it compares', () => {
  it("by default: what three's MeshPhongMaterial does differently, and where to see brdf 'three'", async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams());
    const text = await textOf(lab.page, '.lighting-explain');
    for (const part of ['π', 'normalised Blinn-Phong', 'ambient', "brdf 'three'"]) expect(text).toContain(part);
  });

  it("without colour management: why the lecture's numbers look other than three's", async () => {
    await renderedPicture(lab.page, 'lighting', new URLSearchParams({ colorManagement: 'none', compare: 'off' }));
    const text = await textOf(lab.page, '.lighting-explain');
    for (const part of ["lecture's ShaderMaterial", 'no colour management', 'linear', 'gamma']) expect(text).toContain(part);
  });
});
