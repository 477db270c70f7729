// Programs made for the scene compile each light's shape in (slPhongShapedLight: kind, an exact
// decay of 0, 1 or 2, a cut-off or none). Every shape at once, against three's MeshPhongMaterial,
// against our general program (which reads every light's terms from data) and against the twins.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { compare, diffImages } from './lighting/compare';
import { fragmentReference } from './lighting/reference';
import type { LightingSceneSpec, LightSpec } from '../../tools/page/lightingScene';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const SHAPES: LightSpec[] = [
  { kind: 'ambient', color: 0x202020, intensity: 1 },
  { kind: 'directional', color: 0x6080ff, intensity: 0.4, position: [-3, 2, 4], target: [0, 0, 0] },
  { kind: 'point', color: 0xff8040, intensity: 0.3, position: [2, 1, 2], decay: 0 },
  { kind: 'point', color: 0x40ff80, intensity: 1.2, position: [-1.5, -1, 2], distance: 9, decay: 1 },
  { kind: 'point', color: 0xffffff, intensity: 2, position: [0.5, 1.5, 2.5], decay: 2 },
  { kind: 'point', color: 0xff40c0, intensity: 1.5, position: [1.8, -1.2, 1.5], distance: 7, decay: 1.5 },
  { kind: 'spot', color: 0xffe0a0, intensity: 6, position: [-0.5, 2.2, 2.4], target: [0, 0, 0], distance: 8, decay: 2, angle: Math.PI / 9, penumbra: 0.4 },
  { kind: 'spot', color: 0xa0e0ff, intensity: 0.6, position: [1, 0, 3], target: [0, 0.3, 0], decay: 0, angle: Math.PI / 12, penumbra: 0.2 },
  { kind: 'spot', color: 0xc0ffc0, intensity: 2, position: [-2, 0.5, 2], target: [0, -0.3, 0], decay: 1.3, angle: Math.PI / 10, penumbra: 0.6 },
];

const scene = (material: Record<string, unknown>, lights = SHAPES): LightingSceneSpec => ({
  size: 192,
  geometry: { kind: 'sphere', widthSegments: 96, heightSegments: 64 },
  camera: { position: [0.3, 0.2, 3.2], target: [0, 0, 0], fov: 45 },
  lights,
  material: { diffuse: 0xc8743a, specular: 0xffffff, shininess: 40, ...material },
});

type Result = { specialised: EncodedPixels; general: EncodedPixels; three: EncodedPixels; program: string };

describe('lights with their shapes compiled in', () => {
  it("brdf 'three': the program made for eight lights of eight shapes draws what MeshPhongMaterial draws", async () => {
    const r = await h.call<Result>('shapedLightsCompare', scene({ brdf: 'three' }));
    expect(r.program).toMatch(/SL_INLINE_LIGHTS=8 /);
    // one shape each: kind (directional 0, point 1, spot 2) + 4 × decay class (0, 1, 2 exactly, 3 other) + 16 for a cut-off
    const expected = [0, 1 + 0, 1 + 4 + 16, 1 + 8, 1 + 12 + 16, 2 + 8 + 16, 2 + 0, 2 + 12];
    expect(r.program.match(/SL_SHAPE_\d+=\d+/g)!.map((s) => Number(s.split('=')[1]))).toEqual(expected.sort((a, b) => a - b));
    const vsThree = diffImages(decodePixels(r.specialised), decodePixels(r.three));
    expect(vsThree.max, 'against MeshPhongMaterial, worst pixel /255').toBeLessThanOrEqual(1);
    const vsGeneral = diffImages(decodePixels(r.specialised), decodePixels(r.general));
    expect(vsGeneral.max, 'against our general program, worst pixel /255').toBeLessThanOrEqual(1);
  });

  it('the classic model, Phong specular: the same picture as the general program and as the twins', async () => {
    const spec = scene({ specularModel: 'phong' });
    const r = await h.call<Result>('shapedLightsCompare', spec);
    expect(r.program).toMatch(/SL_INLINE_LIGHTS=8 /);
    expect(diffImages(decodePixels(r.specialised), decodePixels(r.general)).max, 'against the general program, /255').toBeLessThanOrEqual(1);
    const c = compare(decodePixels(r.specialised), fragmentReference(spec), 2);
    expect(c.compared).toBeGreaterThan(10000);
    expect(c.withinFraction, `within 2/255 of the twins (worst ${c.worst}/255)`).toBeGreaterThanOrEqual(0.99);
    expect(c.worst, 'worst pixel against the twins, /255').toBeLessThanOrEqual(3);
  });

  it('the same lights in another order get the same program (lights are packed by shape)', async () => {
    const forward = await h.call<Result>('shapedLightsCompare', scene({ brdf: 'three' }));
    const reversed = await h.call<Result>('shapedLightsCompare', scene({ brdf: 'three' }, [...SHAPES].reverse()));
    expect(reversed.program).toBe(forward.program);
    expect(diffImages(decodePixels(reversed.specialised), decodePixels(forward.specialised)).max).toBeLessThanOrEqual(1);
  });
});
