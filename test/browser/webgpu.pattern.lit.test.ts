// `lit: true` under WebGPURenderer: PatternNodeMaterial and TextureNodeMaterial light their
// surface colour with PhongModelNodeMaterial's lighting, and draw what PatternMaterial and
// TextureMaterial draw lit on WebGLRenderer, on the forceWebGL and the native WebGPU backend:
// p99 ≤ 2/255, max ≤ 8/255 (issue 19's bar), under a point and a directional light. The texture
// is mip-mapped and read trilinearly (test/browser/webgpu/scenes/phongNode.ts).
import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';
import { PatternNodeMaterial } from '../../src/webgpu/PatternNodeMaterial';
import { TextureNodeMaterial } from '../../src/webgpu/TextureNodeMaterial';
import { assertWebGPU, decodePixels, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';
import type { LightingSceneSpec, LightSpec } from '../../tools/page/lightingScene';

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

const LIGHTS: LightSpec[] = [
  { kind: 'ambient', color: 0x404040, intensity: 0.5 },
  { kind: 'directional', color: 0xffffff, intensity: 0.9, position: [3, 4, 5], target: [0, 0, 0] },
  { kind: 'point', color: 0xff9955, intensity: 5, position: [-2, 1, 2], distance: 8, decay: 2 },
];
const scene = (material: Record<string, unknown>, lights = LIGHTS): LightingSceneSpec => ({
  size: 160,
  geometry: { kind: 'sphere', widthSegments: 64, heightSegments: 48 },
  camera: { position: [0.3, 0.4, 3.2], target: [0, 0, 0], fov: 45 },
  lights,
  material,
});

const SURFACE = { diffuse: 0xe0d0c0, ambient: 0x6677aa, specular: 0x999999, shininess: 30, emissive: 0x0a0805 };
// Stripes the 160-pixel sphere resolves, blurred in uv: no derivatives, so the comparison sees the
// lighting alone. The derivative modes are compared lit against unlit below.
const PATTERN = { pattern: 'stripes', antialias: 'blur', blur: 0.08, frequency: 6, width: 0.4 };
const CASES = {
  'pattern, Blinn': { surface: 'pattern', material: { ...PATTERN, ...SURFACE } },
  'pattern, Phong, two-sided, ambient = diffuse': { surface: 'pattern', material: { ...PATTERN, ...SURFACE, ambient: null, specularModel: 'phong', twoSided: true } },
  "pattern, brdf 'three'": { surface: 'pattern', material: { ...PATTERN, ...SURFACE, ambient: null, brdf: 'three' } },
  'pattern, Gouraud': { surface: 'pattern', material: { ...PATTERN, ...SURFACE, shading: 'vertex' } },
  'pattern, a fixed point light': { surface: 'pattern', material: { ...PATTERN, ...SURFACE, fixedLights: [{ type: 'point', frame: 'world', position: [0.5, 2, 1.5], color: '#66aaff', intensity: 2, distance: 6, decay: 1.5 }] } },
  'texture, Blinn': { surface: 'texture', material: { ...SURFACE } },
  "texture, brdf 'three'": { surface: 'texture', material: { ...SURFACE, brdf: 'three' } },
  'texture, explicit level 2, Phong': { surface: 'texture', material: { ...SURFACE, lod: 'level', level: 2, specularModel: 'phong' } },
} as const;

describe.each(BACKENDS)('lit PatternNodeMaterial / TextureNodeMaterial on WebGPURenderer (%s backend) against the WebGL classes lit', (backend) => {
  it.each(Object.keys(CASES))('%s, a point and a directional light: p99 ≤ 2/255, max ≤ 8/255', async (name) => {
    const c = CASES[name as keyof typeof CASES];
    const spec = scene(c.material);
    const gl = decodePixels(await h.call<EncodedPixels>('renderWebGLLitSurface', { surface: c.surface, spec }));
    const gpu = decodePixels(await h.call<EncodedPixels>('renderNodeLitSurface', { surface: c.surface, spec, backend }));
    const s = pixelStats(gl, gpu);
    console.log('FIGURE', backend, 'lit', name, formatStats(s));
    expect(s.coverage, 'the sphere covers the image').toBeGreaterThan(0.3);
    expect(s.p99, formatStats(s)).toBeLessThanOrEqual(2);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(8);
  });

  it.each([true, false])('lit switched to %s on a drawn material draws what a new one draws', async (lit) => {
    const spec = scene({ ...PATTERN, ...SURFACE });
    const fresh = decodePixels(await h.call<EncodedPixels>('renderNodeLitSurface', { surface: 'pattern', spec, lit, backend }));
    const switched = decodePixels(await h.call<EncodedPixels>('renderNodeLitSurface', { surface: 'pattern', spec, lit, backend, switchLit: true }));
    const other = decodePixels(await h.call<EncodedPixels>('renderNodeLitSurface', { surface: 'pattern', spec, lit: !lit, backend }));
    expect(pixelStats(fresh, switched).max).toBe(0);
    expect(pixelStats(fresh, other).max, 'lit and unlit differ').toBeGreaterThan(24);
  });

  it('the level controls are seen lit: level 4 is far from level 0', async () => {
    const draw = (level: number) => {
      const spec = scene({ ...SURFACE, lod: 'level', level });
      return h.call<EncodedPixels>('renderNodeLitSurface', { surface: 'texture', spec, backend }).then(decodePixels);
    };
    expect(pixelStats(await draw(0), await draw(4)).max).toBeGreaterThan(24);
  });

  it.each(['pattern', 'texture'] as const)('the lit %s is lit: taking away the directional or the point light moves the picture', async (surface) => {
    const material = surface === 'pattern' ? { ...PATTERN, ...SURFACE } : SURFACE;
    const draw = (lights: LightSpec[]) => h.call<EncodedPixels>('renderNodeLitSurface', { surface, spec: scene(material, lights), backend }).then(decodePixels);
    const all = await draw(LIGHTS);
    for (const kind of ['directional', 'point'] as const) {
      const without = await draw(LIGHTS.filter((l) => l.kind !== kind));
      expect(pixelStats(all, without).max, `without the ${kind} light`).toBeGreaterThan(24);
    }
  });

  // On native WebGPU the derivative-based filters differ from WebGL at a few pixels of the sphere's
  // silhouette, lit or not (measured unlit: max 23–27/255, p99 1/255): SwiftShader's derivatives
  // are per 2×2 quad, from the quad's bottom row on WebGL and its top row on WebGPU
  // (webgpu.parity.test.ts). Lighting must add nothing: the lit picture's worst pixel within 2/255
  // of the unlit one's.
  const DERIVATIVE_CASES = {
    "pattern, 'box' AA": { surface: 'pattern', material: { ...SURFACE, pattern: 'stripes', antialias: 'box', frequency: 6, width: 0.4 } },
    "pattern, 'fwidth' AA": { surface: 'pattern', material: { ...SURFACE, pattern: 'stripes', antialias: 'fwidth', frequency: 6, width: 0.4 } },
    'texture, LOD bias 1.5, Gouraud': { surface: 'texture', material: { ...SURFACE, bias: 1.5, shading: 'vertex' } },
  } as const;
  it.each(Object.keys(DERIVATIVE_CASES))('%s, lit: p99 ≤ 2/255, worst pixel no worse than unlit + 2/255', async (name) => {
    const c = DERIVATIVE_CASES[name as keyof typeof DERIVATIVE_CASES];
    const spec = scene(c.material);
    const stats = async (lit: boolean) => {
      const gl = decodePixels(await h.call<EncodedPixels>('renderWebGLLitSurface', { surface: c.surface, spec, lit }));
      const gpu = decodePixels(await h.call<EncodedPixels>('renderNodeLitSurface', { surface: c.surface, spec, lit, backend }));
      return pixelStats(gl, gpu);
    };
    const [lit, unlit] = [await stats(true), await stats(false)];
    console.log('FIGURE', backend, 'lit', name, formatStats(lit), '| unlit', formatStats(unlit));
    expect(lit.coverage).toBeGreaterThan(0.3);
    expect(lit.p99, formatStats(lit)).toBeLessThanOrEqual(2);
    expect(lit.max, `lit ${formatStats(lit)}; unlit ${formatStats(unlit)}`).toBeLessThanOrEqual(Math.max(8, unlit.max + 2));
  });
});

// Node side: what is not drawn yet says so, in the class's own name.
describe('lit node pattern and texture materials: the lighting option not drawn yet', () => {
  it.each([
    ['PatternNodeMaterial', () => new PatternNodeMaterial({ lit: true, debugView: 'lightCount' })],
    ['TextureNodeMaterial', () => new TextureNodeMaterial({ lit: true, debugView: 'lightCount' })],
  ])('%s warns once that debugView is not drawn, and keeps it', (owner, make) => {
    const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
    try {
      const m = make();
      make();
      const ours = warn.mock.calls.filter((c) => String(c[0]).includes('debugView'));
      expect(ours).toHaveLength(1);
      expect(String(ours[0][0])).toContain(`${owner} does not draw debugView ("lightCount")`);
      expect(m.debugView).toBe('lightCount');
    } finally {
      warn.mockRestore();
    }
  });
});
