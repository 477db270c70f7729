import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';
import { compare, diffImages } from './lighting/compare';
import { fragmentReference, vertexReference } from './lighting/reference';
import type { LightingSceneSpec, LightSpec, V3 } from '../../tools/page/lightingScene';

// GPU pixels against the reference (test/browser/lighting/reference.ts: its own light model,
// sharing no code with the library): within 2/255 per channel on ≥ 99% of the probe's
// interior, and no pixel past 2/255 (measured: worst 2/255, every pixel within 2, in every case).
const TOLERANCE = 2;
const FRACTION = 0.99;
const WORST = 2;

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const sphere = (lights: LightSpec[], material: Record<string, unknown> = {}, extra: Partial<LightingSceneSpec> = {}): LightingSceneSpec => ({
  size: 256,
  geometry: { kind: 'sphere', widthSegments: 160, heightSegments: 120 },
  camera: { position: [0.4, 0.3, 3.2], target: [0, 0, 0], fov: 45 },
  lights,
  material: { diffuse: 0xc8743a, ambient: 0x3355aa, specular: 0xffffff, shininess: 40, ...material },
  ...extra,
});

async function render(spec: LightingSceneSpec): Promise<{ pixels: Pixels; programs: number }> {
  const out = await h.call<{ pixels: EncodedPixels; programs: number }>('renderLighting', spec);
  return { pixels: decodePixels(out.pixels), programs: out.programs };
}

async function expectMatchesReference(spec: LightingSceneSpec, reference = fragmentReference(spec)) {
  const { pixels } = await render(spec);
  const c = compare(pixels, reference, TOLERANCE);
  console.log(`[lighting] ${expect.getState().currentTestName}: worst ${c.worst}/255, ${(c.withinFraction * 100).toFixed(2)}% within ${TOLERANCE}/255 over ${c.compared} px`);
  expect(c.compared, 'enough interior pixels to judge').toBeGreaterThan(15000);
  expect(c.range, 'the reference image is not flat').toBeGreaterThan(30);
  expect(c.withinFraction, `within ${TOLERANCE}/255 (worst ${c.worst}/255)`).toBeGreaterThanOrEqual(FRACTION);
  expect(c.worst, `the worst pixel within ${WORST}/255`).toBeLessThanOrEqual(WORST);
  return { pixels, comparison: c };
}

const DIRECTIONAL: LightSpec = { kind: 'directional', color: 0xffffff, intensity: 1, position: [3, 4, 5], target: [0, 0, 0] };
const POINT: LightSpec = { kind: 'point', color: 0xffcc88, intensity: 6, position: [1.6, 1.2, 2.0], distance: 8, decay: 2 };
const SPOT: LightSpec = { kind: 'spot', color: 0x88ccff, intensity: 10, position: [-0.5, 2.2, 2.4], target: [0, 0, 0], angle: Math.PI / 11, penumbra: 0.4, decay: 1.5 };
const HEMI: LightSpec = { kind: 'hemisphere', color: 0x99bbff, groundColor: 0x553311, intensity: 1.2, position: [0.3, 1, 0.2] };
const AMBIENT: LightSpec = { kind: 'ambient', color: 0x808080, intensity: 1 };

describe('PhongModelMaterial against the reference, each of three.js’s lights alone', () => {
  it('AmbientLight: c_e + c_a·l_a with the material’s own ambient colour', async () => {
    // A faint directional light keeps the image from being flat; the ambient term dominates.
    await expectMatchesReference(sphere([AMBIENT, { ...DIRECTIONAL, intensity: 0.15 }], { emissive: 0x101010 }));
  });
  it('HemisphereLight: mix(ground, sky, 0.5·n·up + 0.5) into l_a', async () => {
    await expectMatchesReference(sphere([HEMI], { specular: 0x000000 }));
  });
  it('DirectionalLight', async () => {
    await expectMatchesReference(sphere([DIRECTIONAL]));
  });
  it('PointLight with distance cut-off and decay', async () => {
    await expectMatchesReference(sphere([POINT]));
  });
  it('SpotLight with cone and penumbra crossing the sphere', async () => {
    await expectMatchesReference(sphere([SPOT, { ...AMBIENT, intensity: 0.2 }]));
  });
  it('three lights of different kinds together', async () => {
    await expectMatchesReference(sphere([DIRECTIONAL, POINT, SPOT, { ...AMBIENT, intensity: 0.3 }]));
  });
});

describe('specular models, spaces, sides and colour sources', () => {
  it('Blinn-Phong (n·h)^p and Phong (e·r)^p each match, and differ from each other', async () => {
    const blinn = await expectMatchesReference(sphere([DIRECTIONAL], { specularModel: 'blinn', shininess: 60 }));
    const phong = await expectMatchesReference(sphere([DIRECTIONAL], { specularModel: 'phong', shininess: 60 }));
    expect(diffImages(blinn.pixels, phong.pixels).max).toBeGreaterThan(20);
  });

  it("'view' and 'world' space both match, and agree within 1/255", async () => {
    const lights = [DIRECTIONAL, POINT, SPOT];
    const view = await expectMatchesReference(sphere(lights, { space: 'view' }));
    const world = await expectMatchesReference(sphere(lights, { space: 'world' }));
    expect(diffImages(view.pixels, world.pixels).max).toBeLessThanOrEqual(1);
  });

  it('an orthographic camera: one eye direction for every pixel, in both spaces', async () => {
    const ortho = { camera: { position: [0.4, 0.3, 3.2] as [number, number, number], target: [0, 0, 0] as [number, number, number], fov: 45, orthographic: 1.25 } };
    const view = await expectMatchesReference(sphere([DIRECTIONAL, POINT], { space: 'view' }, ortho));
    const world = await expectMatchesReference(sphere([DIRECTIONAL, POINT], { space: 'world' }, ortho));
    expect(diffImages(view.pixels, world.pixels).max).toBeLessThanOrEqual(1);
  });

  it("'view' and 'world' agree on a non-uniformly scaled, rotated mesh (normals by the inverse transpose)", async () => {
    const run = (space: string) => h.call<{ meshPixels: EncodedPixels; instancedPixels: EncodedPixels }>('renderInstancedPair', sphere([DIRECTIONAL, POINT], { space }));
    const [v, w] = await Promise.all([run('view'), run('world')]);
    expect(diffImages(decodePixels(v.meshPixels), decodePixels(w.meshPixels)).max).toBeLessThanOrEqual(1);
    expect(diffImages(decodePixels(v.instancedPixels), decodePixels(w.instancedPixels)).max).toBeLessThanOrEqual(1);
  });

  it('twoSided lights the back of a plane from the viewer’s side (|n·l|)', async () => {
    const spec: LightingSceneSpec = {
      size: 256,
      geometry: { kind: 'plane' },
      camera: { position: [0.5, 0.4, -2.6], target: [0, 0, 0], fov: 50 },
      lights: [{ kind: 'point', color: 0xffffff, intensity: 3, position: [0.3, 0.2, -1.2], decay: 1 }],
      material: { twoSided: true, diffuse: 0x88aa55, specular: 0xffffff, shininess: 20 },
    };
    await expectMatchesReference(spec);
    // One-sided, the same back face is culled: nothing of the lit plane remains.
    const oneSided = await render({ ...spec, material: { ...spec.material, twoSided: false } });
    const lit = fragmentReference(spec);
    let bright = 0;
    for (let k = 0; k < 256 * 256; k++) if (lit.mask[k] && oneSided.pixels.data[k * 4 + 1] > 10) bright++;
    expect(bright).toBe(0);
  });

  it('vertexColors multiplies c_d and c_a by the colour attribute', async () => {
    await expectMatchesReference(sphere([DIRECTIONAL, { ...AMBIENT, intensity: 0.4 }], { diffuse: 0xffffff, ambient: 0xffffff }, { vertexColors: true }));
  });

  it('map multiplies c_d and c_a by the sRGB-decoded texture', async () => {
    await expectMatchesReference(sphere([DIRECTIONAL, { ...AMBIENT, intensity: 0.4 }], { diffuse: 0xffffff, ambient: 0xffffff, specular: 0x333333 }, { texture: true }));
  });
});

describe('any three.js mesh', () => {
  it('an InstancedMesh (instance transform and instanceColor) draws as the same Mesh with that transform and colour', async () => {
    const out = await h.call<{ meshPixels: EncodedPixels; instancedPixels: EncodedPixels }>('renderInstancedPair', sphere([DIRECTIONAL, POINT, { ...AMBIENT, intensity: 0.3 }]));
    const a = decodePixels(out.meshPixels);
    const b = decodePixels(out.instancedPixels);
    const d = diffImages(a, b);
    expect(d.max).toBeLessThanOrEqual(1);
    // and something was drawn
    expect(a.data.some((v, i) => i % 4 === 1 && v > 40)).toBe(true);
  });

  it('a BatchedMesh (instance transform and colour) draws as the same Mesh with that transform and colour', async () => {
    const out = await h.call<{ meshPixels: EncodedPixels; batchedPixels: EncodedPixels }>('renderBatchedPair', sphere([DIRECTIONAL, POINT, { ...AMBIENT, intensity: 0.3 }]));
    const a = decodePixels(out.meshPixels);
    const b = decodePixels(out.batchedPixels);
    expect(diffImages(a, b).max).toBeLessThanOrEqual(1);
    expect(a.data.some((v, i) => i % 4 === 0 && v > 40)).toBe(true);
  });

  it('a morph target and a SkinnedMesh draw as the same Mesh transformed', async () => {
    const out = await h.call<Record<string, EncodedPixels>>('renderDeformerPairs', sphere([DIRECTIONAL, POINT], {}, { camera: { position: [0.4, 0.3, 4.5], target: [0, 0, 0], fov: 45 } }));
    const [scaled, morphed, moved, skinned] = ['scaled', 'morphed', 'moved', 'skinned'].map((k) => decodePixels(out[k]));
    // the deformation really happened: the scaled and moved pictures differ a lot
    expect(diffImages(scaled, moved).fractionOver(20)).toBeGreaterThan(0.05);
    const morph = diffImages(scaled, morphed);
    const skin = diffImages(moved, skinned);
    console.log(`[lighting] morph vs scaled: max ${morph.max}/255, >2/255 ${(morph.fractionOver(2) * 100).toFixed(3)}%; skinned vs moved: max ${skin.max}/255, >2/255 ${(skin.fractionOver(2) * 100).toFixed(3)}%`);
    expect(morph.fractionOver(2)).toBeLessThan(0.002);
    expect(skin.fractionOver(2)).toBeLessThan(0.002);
    // measured: max 0/255 for both
    expect(morph.max, 'worst pixel, morphed vs scaled, /255').toBeLessThanOrEqual(1);
    expect(skin.max, 'worst pixel, skinned vs moved, /255').toBeLessThanOrEqual(1);
  });

  for (const shading of ['fragment', 'vertex']) {
    it(`morph-target colours blend as three blends them (${shading} shading)`, async () => {
      const out = await h.call<Record<string, EncodedPixels>>('renderMorphColorPair', sphere([DIRECTIONAL, { ...AMBIENT, intensity: 0.3 }], { shading }));
      const [morphed, blended, unmorphed] = ['morphed', 'blended', 'unmorphed'].map((k) => decodePixels(out[k]));
      expect(diffImages(morphed, blended).max).toBeLessThanOrEqual(1);
      expect(diffImages(morphed, unmorphed).fractionOver(20)).toBeGreaterThan(0.2);
    });
  }

  it('an RGBA colour attribute works as the RGB one', async () => {
    const out = await h.call<{ rgbPixels: EncodedPixels; rgbaPixels: EncodedPixels }>('renderRgbaVertexColors', sphere([DIRECTIONAL]));
    expect(diffImages(decodePixels(out.rgbPixels), decodePixels(out.rgbaPixels)).max).toBeLessThanOrEqual(1);
  });
});

describe('output: tone mapping and colour space exactly as three’s own materials', () => {
  for (const [toneMapping, outputColorSpace] of [['none', 'srgb'], ['aces', 'srgb'], ['agx', 'srgb'], ['neutral', 'linear'], ['reinhard', 'linear']]) {
    it(`${toneMapping} tone mapping, ${outputColorSpace} output: emissive equals MeshBasicMaterial within 1/255`, async () => {
      const out = await h.call<{ ours: EncodedPixels; three: EncodedPixels }>('renderEmissiveVsBasic', { size: 64, toneMapping, outputColorSpace, colors: [0xff8040, 0x3366cc, 0xffffff, 0x20a060] });
      const ours = decodePixels(out.ours);
      const three = decodePixels(out.three);
      expect(diffImages(ours, three).max).toBeLessThanOrEqual(1);
      expect(new Set(Array.from(ours.data.filter((_, i) => i % 4 === 0))).size).toBeGreaterThan(2);
    });
  }
});

describe('fixedLights: lights owned by the material', () => {
  const at = (position: [number, number, number], frame: 'view' | 'world') =>
    sphere([], { fixedLights: [{ type: 'directional', frame, direction: [0.3, 0.6, 1], intensity: 1 }, { type: 'point', frame, position: [1, 1, 2], intensity: 2, decay: 1 }] }, {
      camera: { position, target: [0, 0, 0], fov: 45 },
    });
  const A: [number, number, number] = [0, 0, 3.2];
  // Same distance as A, seen from elsewhere: only the camera's orientation differs.
  const B = [2.4, 1.2, 1.8].map((c) => (c * 3.2) / Math.hypot(2.4, 1.2, 1.8)) as [number, number, number];

  it("a 'view' light follows the camera: same image from two camera positions", async () => {
    const a = await expectMatchesReference(at(A, 'view'));
    const b = await expectMatchesReference(at(B, 'view'));
    // The sphere is symmetric and the light moves with the camera: the pictures agree.
    // Over the whole frame the silhouette's pixels may flip (measured: max 165/255 there, 0.018% of
    // pixels over 2/255); inside the sphere (the reference's interior mask) the worst pixel is bounded
    // (measured: 1/255).
    const d = diffImages(a.pixels, b.pixels);
    const inside = diffImages(a.pixels, b.pixels, fragmentReference(at(A, 'view')).mask);
    console.log(`[lighting] view light from A and B: max ${d.max}/255, >2/255 ${(d.fractionOver(2) * 100).toFixed(3)}%; inside: max ${inside.max}/255`);
    expect(d.fractionOver(2)).toBeLessThan(0.01);
    expect(inside.max, 'worst pixel inside the sphere, /255').toBeLessThanOrEqual(2);
  });

  it("a 'world' light stays put: the picture changes when the camera moves", async () => {
    const a = await expectMatchesReference(at(A, 'world'));
    const b = await expectMatchesReference(at(B, 'world'));
    expect(diffImages(a.pixels, b.pixels).fractionOver(10)).toBeGreaterThan(0.2);
  });
});

describe("shading: 'vertex' (Gouraud)", () => {
  const coarse = (shading: string) =>
    sphere([DIRECTIONAL, { ...POINT, intensity: 3 }], { shading, shininess: 60 }, { geometry: { kind: 'sphere', widthSegments: 14, heightSegments: 9 } });

  it('matches the model evaluated at the vertices and interpolated', async () => {
    const spec = coarse('vertex');
    await expectMatchesReference(spec, vertexReference(spec));
  });

  it('differs visibly from per-fragment shading at the highlight', async () => {
    const vertex = await render(coarse('vertex'));
    const fragment = await render(coarse('fragment'));
    expect(diffImages(vertex.pixels, fragment.pixels).max).toBeGreaterThan(40);
  });
});

describe('three.js lights never rebuild the program', () => {
  const spec = sphere([DIRECTIONAL, POINT]);

  it('hiding, showing, adding and removing lights keeps renderer.info.programs.length', async () => {
    const counts = await h.call<Record<string, number>>('programCountsUnderLightChanges', { spec, which: 'ours' });
    const values = Object.values(counts);
    expect(values.length).toBeGreaterThan(5);
    expect(new Set(values).size, JSON.stringify(counts)).toBe(1);
  });

  it('while MeshPhongMaterial compiles a new program for the same changes (three.js issue 20304)', async () => {
    const counts = await h.call<Record<string, number>>('programCountsUnderLightChanges', { spec, which: 'three' });
    expect(counts['add five more point lights']).toBeGreaterThan(counts.start);
  });

  it("lightLoop 'unrolled' trades that away on purpose: same pixels, one program per light count", async () => {
    await expectMatchesReference(sphere([DIRECTIONAL, POINT, SPOT, { ...AMBIENT, intensity: 0.3 }], { lightLoop: 'unrolled' }));
    const counts = await h.call<Record<string, number>>('programCountsUnderLightChanges', { spec: sphere([DIRECTIONAL, POINT], { lightLoop: 'unrolled' }), which: 'ours' });
    expect(counts['add a point light']).toBeGreaterThan(counts.start);
    // back to a count seen before: the cached program is reused
    expect(counts['show it again']).toBe(counts['hide first light']);
  });

  it('the pixels follow the lights: hidden, all hidden, moved, shown again — as a fresh render of each', async () => {
    const start = [AMBIENT, DIRECTIONAL, POINT];
    const steps = [
      start,
      [AMBIENT, { ...DIRECTIONAL, visible: false }, POINT],
      [AMBIENT, { ...DIRECTIONAL, visible: false }, { ...POINT, visible: false }],
      [AMBIENT, DIRECTIONAL, { ...POINT, position: [-1.5, 0.5, 2] as V3, intensity: 3 }],
    ];
    const { inPlace, fresh } = await h.call<{ inPlace: EncodedPixels[]; fresh: EncodedPixels[] }>('renderLightSteps', { spec: sphere(start), steps });
    inPlace.forEach((pixels, i) => expect(diffImages(decodePixels(pixels), decodePixels(fresh[i])).max, `step ${i}`).toBe(0));
    // and the steps do differ from each other
    expect(diffImages(decodePixels(inPlace[1]), decodePixels(inPlace[2])).max).toBeGreaterThan(20);
  });

  it('an option that needs another program does get one', async () => {
    const { before, after } = await h.call<{ before: number; after: number }>('programCountAfterModelChange', spec);
    expect(after).toBeGreaterThan(before);
  });
});
