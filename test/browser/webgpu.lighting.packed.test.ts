// PackedLighting (renderer.lighting = new PackedLighting()): a sequence of light changes (add,
// remove, hide, show, recolour, dim) rebuilds no node material, ours, three's lit (Phong, Standard) or unlit, where
// three's default lighting rebuilds each of them at every change of the light set; and every
// step's picture equals three's lighting.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, decodePixels, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';
import { fiveLightScene } from '../../tools/page/fiveLightScene';

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

interface Sequence {
  first: number;
  perStep: Record<string, number>;
  pictures: EncodedPixels[];
  webgpu: boolean;
}
const spec = fiveLightScene({ ambient: 0x3355aa, specular: 0xffffff, shininess: 40 }, 160);
// The light-set changes (not recolouring or dimming, which are uniforms in both).
const SET_CHANGES = ['add a point light', 'add a spot light', 'hide the directional light', 'show it again', 'remove the point light', 'add a second directional light', 'remove every light'];

// The same with PhongModelNodeMaterial per vertex (its lights built in the vertex stage).
const CASES = BACKENDS.flatMap((backend) => [
  [backend, 'per fragment', spec],
  [backend, 'Gouraud', { ...spec, material: { ...spec.material, shading: 'vertex' } }],
] as const);

describe.each(CASES)('PackedLighting on WebGPURenderer (%s backend), PhongModelNodeMaterial %s', (backend, shading, spec) => {
  let packed: Sequence;
  let three: Sequence;
  beforeAll(async () => {
    packed = await h.call<Sequence>('lightSequence', { backend, lighting: 'packed', spec });
    three = await h.call<Sequence>('lightSequence', { backend, lighting: 'three', spec });
    console.log('FIGURE builds', backend, shading, JSON.stringify({ packed: [packed.first, packed.perStep], three: [three.first, three.perStep] }));
  });

  it('ran on the backend asked for', () => {
    expect(packed.webgpu).toBe(backend === 'webgpu');
    expect(three.webgpu).toBe(backend === 'webgpu');
  });

  it('builds each material once, and never again over the light sequence', () => {
    // the first frame builds the four spheres' materials and the output pass, as three's lighting does
    expect(packed.first, 'builds of the first frame').toBe(three.first);
    expect(packed.first).toBeGreaterThanOrEqual(4);
    expect(packed.perStep).toEqual(Object.fromEntries(Object.keys(packed.perStep).map((k) => [k, 0])));
  });

  it("three's default lighting rebuilds all four materials at every change of the light set (the oracle)", () => {
    for (const step of SET_CHANGES) expect(three.perStep[step], step).toBeGreaterThanOrEqual(4);
  });

  it("draws every step as three's lighting draws it", () => {
    expect(packed.pictures.length).toBe(three.pictures.length);
    const maxima: number[] = [];
    packed.pictures.forEach((p, i) => {
      const s = pixelStats(decodePixels(p), decodePixels(three.pictures[i]));
      maxima.push(s.max);
      // the last step has no lights: the unlit sphere alone is drawn
      expect(s.coverage, `step ${i}: something is drawn`).toBeGreaterThan(i < packed.pictures.length - 1 ? 0.2 : 0.05);
      expect(s.max, `step ${i}: ${formatStats(s)}`).toBeLessThanOrEqual(1);
    });
    console.log('FIGURE pixels', backend, shading, 'max /255 per step', maxima.join(' '));
  });
});

describe.each(BACKENDS)('PackedLighting beside three’s own light nodes (%s backend)', (backend) => {
  it('draws a shadow-casting light (three’s path) with packed lights as three’s lighting draws them', async () => {
    const packed = decodePixels(await h.call<EncodedPixels>('shadowedPicture', { backend, lighting: 'packed', shadow: true }));
    const three = decodePixels(await h.call<EncodedPixels>('shadowedPicture', { backend, lighting: 'three', shadow: true }));
    const unshadowed = decodePixels(await h.call<EncodedPixels>('shadowedPicture', { backend, lighting: 'packed', shadow: false }));
    const s = pixelStats(packed, three);
    console.log('FIGURE shadow', backend, formatStats(s));
    expect(s.coverage).toBeGreaterThan(0.5);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(1);
    // the shadow is there: the same scene without it differs
    const shadow = pixelStats(packed, unshadowed);
    expect(shadow.max, `with and without the shadow: ${formatStats(shadow)}`).toBeGreaterThan(24);
    expect(shadow.fractionOver(24), 'the shadow covers some of the ground').toBeGreaterThan(0.01);
  });
});
