// One picture, both renderers (issue 19 §4): each scene drawn by WebGLRenderer with our GLSL
// classes (src/materials) and by WebGPURenderer with our node classes (src/webgpu), on three's
// WebGL2 backend (forceWebGL) and on native WebGPU, compared pixel against pixel: p99 ≤ 2/255 and
// the worst pixel ≤ 8/255. The scenes are the other WebGPU tests' (test/browser/webgpu,
// test/browser/webgpu-pattern, tools/page); what is new here is the shadowed, fogged scene and fog
// on the pattern and texture planes. Each case prints its figures (FIGURE parity …).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';
import { fiveLightScene } from '../../tools/page/fiveLightScene';
import { SHADOW_FOG } from '../../tools/page/shadowFogScene';
import type { PlaneView } from '../../tools/page/patternPlane';

type Backend = (typeof BACKENDS)[number];
let lights: HarnessPage;
let surfaces: HarnessPage;
beforeAll(async () => {
  lights = await openWebGPUHarness();
  surfaces = await openHarness('/test/browser/webgpu-pattern/index.html');
  await assertWebGPU(lights.page);
  await assertWebGPU(surfaces.page);
});
afterAll(async () => {
  await lights?.close();
  await surfaces?.close();
});

const SURFACE = { diffuse: 0xc8743a, ambient: 0x3355aa, specular: 0xffffff, shininess: 40, emissive: 0x050505 };
// Gouraud's facets and interpolated highlights are what the comparison must see: 16 × 10 quads.
const COARSE = { kind: 'sphere', widthSegments: 16, heightSegments: 10 } as const;
// MeshPhongMaterial's maths (ambient = diffuse), its parameters by three's names.
const THREE_BRDF = { brdf: 'three', ambient: null, diffuse: 0xc8b090, specular: 0x666666, shininess: 30 };
// As in webgpu.pattern.picture.test.ts: looking down 28° (the top row 3° from grazing), yawed 5°.
const GRAZING: PlaneView = { kind: 'grazing', height: 1, pitchDeg: 28, yawDeg: 5, fov: 50 };
const PLANE = { width: 200, height: 150, view: GRAZING };
const PLANE_FOG: [number, number, number] = [0x8899aa, 2, 14];
const STRIPES = { pattern: 'stripes', antialias: 'box', frequency: 60, width: 0.4 };
const TEXTURE = { repeat: 40, material: { lod: 'auto', bias: 1.5 } };

/** A scene: the page it is drawn on, and its scene functions' names and arguments there. */
interface Case {
  page: () => HarnessPage;
  gl: [string, object];
  node: [string, object];
  /** The same scene without what the case is about (WebGL): it must look different, or the case proves nothing. */
  control?: { label: string; gl: [string, object] };
}
const phong = (spec: object): Case => ({ page: () => lights, gl: ['renderWebGLPhong', spec], node: ['renderNodePhong', { spec }] });
// The lights' shadows filtered by webglShadowFilter (src/webgpu): WebGLRenderer's PCF taps.
const shadowFog = (control: { label: string; spec: object }): Case => ({
  page: () => lights,
  gl: ['renderWebGLShadowFog', { spec: SHADOW_FOG, material: THREE_BRDF }],
  node: ['renderNodeShadowFog', { spec: SHADOW_FOG, material: THREE_BRDF, filter: 'webgl' }],
  control: { label: control.label, gl: ['renderWebGLShadowFog', { spec: control.spec, material: THREE_BRDF }] },
});
const plane = (gl: string, node: string, args: object, fog: boolean): Case => ({
  page: () => surfaces,
  gl: [gl, { ...args, ...(fog ? { fog: PLANE_FOG } : {}) }],
  node: [node, { ...args, ...(fog ? { fog: PLANE_FOG } : {}) }],
  ...(fog ? { control: { label: 'without the fog', gl: [gl, args] as [string, object] } } : {}),
});

// Unlit on a sphere: derivatives at the silhouette, where a 2×2 quad is half outside the triangle.
const RIM = { diffuse: 0xe0d0c0, ambient: 0x6677aa, specular: 0x999999, shininess: 30, emissive: 0x0a0805 };
const rim = (surface: 'pattern' | 'texture', material: object): Case => {
  const spec = { size: 160, geometry: { kind: 'sphere', widthSegments: 64, heightSegments: 48 }, camera: { position: [0.3, 0.4, 3.2], target: [0, 0, 0], fov: 45 }, lights: [], material };
  return { page: () => lights, gl: ['renderWebGLLitSurface', { surface, spec, lit: false }], node: ['renderNodeLitSurface', { surface, spec, lit: false }] };
};

const CASES: Record<string, Case> = {
  'the classic model (Blinn) with five kinds of lights': phong(fiveLightScene({ ...SURFACE, specularModel: 'blinn' })),
  "Phong (specularModel 'phong') with five kinds of lights": phong(fiveLightScene({ ...SURFACE, specularModel: 'phong' })),
  "Gouraud (shading 'vertex') on a coarse sphere": phong({ ...fiveLightScene({ ...SURFACE, shading: 'vertex' }), geometry: COARSE }),
  "brdf 'three' under fog and two shadow-casting lights: the shadows seen": shadowFog({ label: 'without the shadows', spec: { ...SHADOW_FOG, shadows: false } }),
  "brdf 'three' under fog and two shadow-casting lights: the fog seen": shadowFog({ label: 'without the fog', spec: { ...SHADOW_FOG, fog: null } }),
  'stripes with box AA on a grazing plane': plane('patternPictureGL', 'patternPictureNode', { ...PLANE, material: STRIPES }, false),
  'stripes with box AA on a grazing plane, under fog': plane('patternPictureGL', 'patternPictureNode', { ...PLANE, material: STRIPES }, true),
  'TextureMaterial with a LOD bias of +1.5 on a grazing plane': plane('texturePictureGL', 'texturePictureNode', { ...PLANE, ...TEXTURE }, false),
  'TextureMaterial with a LOD bias of +1.5, under fog': plane('texturePictureGL', 'texturePictureNode', { ...PLANE, ...TEXTURE }, true),
};

async function draw(page: HarnessPage, [scene, args]: [string, object], backend?: Backend): Promise<Pixels> {
  return decodePixels(await page.call<EncodedPixels>(scene, backend ? { ...args, backend } : args));
}

describe.each(BACKENDS)('one picture, both renderers: WebGPURenderer (%s backend) with the node classes against WebGLRenderer with the GLSL classes', (backend) => {
  // three's own PCF filter node takes other taps than WebGLRenderer's chunks (webglShadowFilter.ts
  // says how): only penumbra pixels differ, by up to 13/255 here (measured), the rest as above.
  it("brdf 'three' under fog and shadows, three's own PCF filter node: only the penumbrae differ", async () => {
    const args = { spec: SHADOW_FOG, material: THREE_BRDF };
    const gl = await draw(lights, ['renderWebGLShadowFog', args]);
    const node = await draw(lights, ['renderNodeShadowFog', { ...args, filter: 'three' }], backend);
    const s = pixelStats(gl, node);
    console.log(`FIGURE parity ${backend} shadows with three's PCF filter node: ${formatStats(s)}`);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.p999, formatStats(s)).toBeLessThanOrEqual(4);
    expect(s.mean, formatStats(s)).toBeLessThanOrEqual(0.1);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(16);
  });

  // Not at the bar on native WebGPU, bounded to what was measured (and why):
  // - a sphere's silhouette under derivative-based filters (box and fwidth stripes, the texture's
  //   automatic level): SwiftShader's dFdx (GLSL) and dpdx (WGSL) are both coarse, one value per
  //   2×2 quad taken from the quad's first row in memory, which is the picture's bottom row on
  //   WebGL and its top row on WebGPU. Where the quad's other row extrapolates the triangle far
  //   past its edge, the two footprints differ: max 23–27/255 on a few rim pixels (measured),
  //   elsewhere equal. Both APIs compile to the same hardware derivative, so on a GPU whose
  //   derivatives are per pixel the two agree; copying WebGL's row choice into the WGSL would
  //   buy the bar here with a per-quad derivative there;
  // - the height map read at level 1 in the vertex stage: three's WebGPU backend makes the map's
  //   mip levels with its own render pass, WebGL with glGenerateMipmap, and the levels differ by
  //   a step or so: the displaced hills move by a fraction of a pixel, so silhouette pixels swap
  //   between hill and background (max 207/255, p99.9 51/255, mean 0.26/255, measured). Read at level 0 the same hills differ by ≤ 18/255
  //   at 3 pixels. forceWebGL meets the bar in both (its mip levels are glGenerateMipmap's).
  const BOUNDED = {
    "stripes with box AA on a sphere: its silhouette's quads": { c: rim('pattern', { ...RIM, pattern: 'stripes', antialias: 'box', frequency: 6, width: 0.4 }), p999: 6, max: 32, mean: 0.1 },
    "stripes with fwidth AA on a sphere: its silhouette's quads": { c: rim('pattern', { ...RIM, pattern: 'stripes', antialias: 'fwidth', frequency: 6, width: 0.4 }), p999: 6, max: 32, mean: 0.1 },
    'TextureMaterial with a LOD bias of +1.5 on a sphere': { c: rim('texture', { ...RIM, bias: 1.5 }), p999: 6, max: 32, mean: 0.1 },
    'a height map read at level 1 (TextureMaterial’s displacementLevel)': {
      c: { page: () => surfaces, gl: ['heightPictureGL', { width: 200, height: 150 }], node: ['heightPictureNode', { width: 200, height: 150 }] } as Case,
      p999: 64,
      max: 224,
      mean: 0.3,
    },
  };
  it.each(Object.keys(BOUNDED))('%s: p99 ≤ 2/255 (4/255 for the height map on native WebGPU), the rest bounded', async (name) => {
    const { c, ...bound } = BOUNDED[name as keyof typeof BOUNDED];
    const s = pixelStats(await draw(c.page(), c.gl), await draw(c.page(), c.node, backend));
    console.log(`FIGURE parity ${backend} ${name}: ${formatStats(s)}`);
    expect(s.coverage).toBeGreaterThan(0.3);
    const native = backend === 'webgpu';
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(native && name.startsWith('a height map') ? 4 : 2);
    expect(s.p999, formatStats(s)).toBeLessThanOrEqual(native ? bound.p999 : 2);
    expect(s.mean, formatStats(s)).toBeLessThanOrEqual(native ? bound.mean : 0.1);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(native ? bound.max : 8);
  });

  it.each(Object.keys(CASES))('%s: p99 ≤ 2/255, max ≤ 8/255', async (name) => {
    const c = CASES[name];
    const gl = await draw(c.page(), c.gl);
    const node = await draw(c.page(), c.node, backend);
    const s = pixelStats(gl, node);
    console.log(`FIGURE parity ${backend} ${name}: ${formatStats(s)}`);
    expect(s.coverage, 'the scene covers the image').toBeGreaterThan(0.3);
    if (c.control) {
      const without = pixelStats(gl, await draw(c.page(), c.control.gl));
      expect(without.fractionOver(24), `${c.control.label}, ${formatStats(without)}`).toBeGreaterThan(0.02);
    }
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
  });
});
