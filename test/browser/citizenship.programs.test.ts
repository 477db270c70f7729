// No program is rebuilt when shadow-casting lights come and go: one PhongModelMaterial scene
// (brdf 'three', shadow map on, PCF) keeps its programs while directional, spot and point
// lights that cast shadows are added (up to 4 directional + spot and 2 point), hidden, stop
// casting, are shown again and removed. Counted two ways: the programs the renderer holds
// (renderer.info.programs, less the shadow passes' own MeshDepthMaterial/MeshDistanceMaterial
// ones), and the distinct programs the scene's two materials were drawn with. MeshPhongMaterial
// in the same steps is drawn with new programs — which shows the count would catch a rebuild.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

interface Counts {
  counts: Record<string, number>;
  drawnWith: Record<string, number[]>;
  distinct: number;
  types: string[];
  material: string;
}

describe('programs while shadow-casting lights change', () => {
  it('PhongModelMaterial: the program count never changes, and each material is drawn with one program throughout', async () => {
    const out = await h.call<Counts>('citizenshipProgramCounts', { which: 'ours' });
    console.log(`[citizenship] programs, ours (${out.material}): held ${JSON.stringify(out.counts)}; drawn with (sphere, floor) ${JSON.stringify(out.drawnWith)}`);
    const first = out.counts['first frame'];
    expect(out.types, 'our material’s program is among the counted ones').toContain(out.material);
    for (const [step, n] of Object.entries(out.counts)) expect(n, `programs held after "${step}"`).toBe(first);
    for (const [step, ids] of Object.entries(out.drawnWith)) expect(ids, `programs drawn with after "${step}"`).toEqual(out.drawnWith['first frame']);
  });

  it('MeshPhongMaterial, as a check that the count catches rebuilds: drawn with new programs in the same steps', async () => {
    const out = await h.call<Counts>('citizenshipProgramCounts', { which: 'three' });
    console.log(`[citizenship] programs, three: held ${JSON.stringify(out.counts)}; drawn with (sphere, floor) ${JSON.stringify(out.drawnWith)}; distinct ${out.distinct}`);
    expect(out.distinct).toBeGreaterThan(3);
  });
});
