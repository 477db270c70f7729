// One picture, both renderers: the classic model with five kinds of lights drawn by WebGLRenderer
// with PhongModelMaterial and by WebGPURenderer with PhongModelNodeMaterial, on its WebGL2 backend
// (forceWebGL) and on native WebGPU; and brdf 'three' against three's MeshPhongNodeMaterial.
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

const SURFACE = { diffuse: 0xc8743a, ambient: 0x3355aa, specular: 0xffffff, shininess: 40, emissive: 0x050505 };
const FIXED = [
  { type: 'directional', frame: 'view', direction: [0.3, 0.2, 1], color: '#ffeedd', intensity: 0.4 },
  { type: 'point', frame: 'world', position: [0.5, 2, 1.5], color: '#66aaff', intensity: 3, distance: 6, decay: 1.5 },
];
const MODELS = {
  'Blinn-Phong': { ...SURFACE, specularModel: 'blinn' },
  Phong: { ...SURFACE, specularModel: 'phong' },
  'Phong, two-sided, ambient = diffuse': { ...SURFACE, ambient: null, specularModel: 'phong', twoSided: true },
  "brdf 'three' (MeshPhongMaterial's maths)": { ...SURFACE, ambient: null, brdf: 'three' },
  "brdf 'three', own ambient colour": { ...SURFACE, brdf: 'three' },
  "brdf 'three', Phong lobe, two-sided": { ...SURFACE, ambient: null, brdf: 'three', specularModel: 'phong', twoSided: true },
  'fixed lights (a view-space directional, a world-space point) beside the scene’s': { ...SURFACE, fixedLights: FIXED },
  'Gouraud (Blinn, fixed lights) on a coarse sphere': { ...SURFACE, shading: 'vertex', fixedLights: FIXED },
  'Gouraud (Blinn) on a coarse sphere': { ...SURFACE, shading: 'vertex', specularModel: 'blinn' },
  'Gouraud (Phong, vertex colours) on a coarse sphere': { ...SURFACE, shading: 'vertex', specularModel: 'phong' },
};
// Gouraud's facets and interpolated highlights are what the comparison must see: 16 × 10 quads.
const COARSE = { kind: 'sphere', widthSegments: 16, heightSegments: 10 } as const;

describe.each(BACKENDS)('PhongModelNodeMaterial on WebGPURenderer (%s backend) against PhongModelMaterial on WebGLRenderer', (backend) => {
  it.each(Object.keys(MODELS))('%s with five kinds of lights: p99 ≤ 2/255, max ≤ 8/255', async (name) => {
    const gouraud = name.startsWith('Gouraud');
    const base = fiveLightScene(MODELS[name as keyof typeof MODELS]);
    const spec = gouraud ? { ...base, geometry: COARSE, vertexColors: name.includes('vertex colours') } : base;
    const gl = decodePixels(await h.call<EncodedPixels>('renderWebGLPhong', spec));
    const gpu = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const s = pixelStats(gl, gpu);
    console.log('FIGURE', backend, name, formatStats(s));
    expect(s.coverage, 'the sphere covers the image').toBeGreaterThan(0.3);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
  });

  // three's node materials add emissive × emissiveIntensity and displace by displacementMap by
  // themselves: each must be drawn once, as PhongModelMaterial draws it.
  it.each([
    ['classic', 'fragment'],
    ['classic', 'vertex'],
    ['three', 'fragment'],
  ])("brdf '%s', shading '%s': emissive × emissiveIntensity and a displacement map, once each: p99 ≤ 2/255, max ≤ 8/255", async (brdf, shading) => {
    const material = { ...SURFACE, emissive: 0x402010, emissiveIntensity: 1.5, brdf, shading, ...(brdf === 'three' ? { ambient: null } : {}) };
    const spec = { ...fiveLightScene(material), displace: [0.25, -0.1] as [number, number] };
    const gl = decodePixels(await h.call<EncodedPixels>('renderWebGLPhong', spec));
    const gpu = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const s = pixelStats(gl, gpu);
    console.log('FIGURE', backend, 'emissive+displacement', brdf, shading, formatStats(s));
    expect(s.coverage).toBeGreaterThan(0.3);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
    // each is seen: without the displacement, or without the emissive, the picture is far from this one
    const flat = decodePixels(await h.call<EncodedPixels>('renderWebGLPhong', fiveLightScene(material)));
    const dark = decodePixels(await h.call<EncodedPixels>('renderWebGLPhong', { ...spec, material: { ...material, emissive: 0 } }));
    expect(pixelStats(gl, flat).max, 'displacement seen').toBeGreaterThan(24);
    expect(pixelStats(gl, dark).p99, 'emissive seen').toBeGreaterThan(24);
  });

  it('Gouraud is per vertex: on the coarse sphere it is far from the per-fragment picture', async () => {
    const base = fiveLightScene(MODELS['Gouraud (Blinn) on a coarse sphere']);
    const vertex = { ...base, geometry: COARSE };
    const fragment = { ...vertex, material: { ...vertex.material, shading: 'fragment' } };
    const a = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec: vertex }));
    const b = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec: fragment }));
    const s = pixelStats(a, b);
    expect(s.max, formatStats(s)).toBeGreaterThan(24);
  });

  it.each(['classic', 'three'])("brdf '%s' under three's fog, as WebGLRenderer mixes it (in sRGB): p99 ≤ 2/255, max ≤ 8/255", async (brdf) => {
    const spec = { ...fiveLightScene({ ...SURFACE, brdf }), fog: [0x8899aa, 2.4, 4.2] };
    const gl = decodePixels(await h.call<EncodedPixels>('renderWebGLPhong', spec));
    const gpu = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const s = pixelStats(gl, gpu);
    console.log('FIGURE', backend, 'fog', brdf, formatStats(s));
    expect(s.coverage).toBeGreaterThan(0.3);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
  });

  it('fixed lights are drawn: the picture without them is far from it', async () => {
    const spec = fiveLightScene(MODELS['fixed lights (a view-space directional, a world-space point) beside the scene’s']);
    const a = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const b = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec: fiveLightScene(SURFACE) }));
    const s = pixelStats(a, b);
    expect(s.max, formatStats(s)).toBeGreaterThan(24);
  });

  it("brdf 'three' draws what MeshPhongNodeMaterial draws", async () => {
    const params = { color: 0xc8743a, specular: 0x888888, shininess: 40, emissive: 0x050505 };
    const spec = fiveLightScene({ ...params, brdf: 'three' });
    const ours = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const three = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec: { ...spec, material: params }, which: 'three' }));
    const s = pixelStats(ours, three);
    expect(s.coverage).toBeGreaterThan(0.3);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(0);
  });
});
