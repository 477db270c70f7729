import { Color } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { add, dot, normalize, scale, sub, type Vec3 } from '../../src/reference/vec3';
import type { LightingSceneSpec } from '../../tools/page/lightingScene';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { compare } from './lighting/compare';
import { surfaceReference } from './lighting/reference';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const lin = (hex: number): Vec3 => {
  const c = new Color(hex);
  return [c.r, c.g, c.b];
};
const DIFFUSE = 0x8a5a3c;
const SPECULAR = 0x6f6f6f;
const SHININESS = 24;
const LIGHT = { position: [2, 3, 4] as Vec3, intensity: 2.2 };

const spec = (specularModel: 'blinn' | 'phong'): LightingSceneSpec => ({
  size: 192,
  geometry: { kind: 'sphere', widthSegments: 160, heightSegments: 120 },
  camera: { position: [0.4, 0.3, 3.2], target: [0, 0, 0], fov: 45 },
  lights: [{ kind: 'directional', color: 0xffffff, intensity: LIGHT.intensity, position: [...LIGHT.position], target: [0, 0, 0] }],
  material: { brdf: 'three', specularModel, diffuse: DIFFUSE, specular: SPECULAR, shininess: SHININESS },
});

// The formulas as this test states them, written out here (not the library's code):
// three's Lambert c_d/π, Schlick's Fresnel as three approximates it, and either three's
// normalised Blinn-Phong lobe (p/2 + 1)/(4π)·(n·h)^p or the energy-normalised Phong lobe
// (p + 2)/(2π)·(e·r)^p; all times (n·l)·c_light.
function shade(model: 'blinn' | 'phong') {
  const l = normalize(LIGHT.position);
  const cd = lin(DIFFUSE);
  const cs = lin(SPECULAR);
  return (_p: Vec3, n: Vec3, e: Vec3): Vec3 => {
    const nl = Math.max(dot(n, l), 0);
    const hv = normalize(add(l, e));
    const vh = Math.max(dot(e, hv), 0);
    const f = Math.pow(2, (-5.55473 * vh - 6.98316) * vh);
    const F: Vec3 = [cs[0] * (1 - f) + f, cs[1] * (1 - f) + f, cs[2] * (1 - f) + f];
    const r = sub(scale(n, 2 * dot(n, l)), l);
    const lobe = model === 'phong' ? ((SHININESS + 2) / (2 * Math.PI)) * Math.pow(Math.max(dot(e, r), 0), SHININESS) : ((SHININESS / 2 + 1) / (4 * Math.PI)) * Math.pow(Math.max(dot(n, hv), 0), SHININESS);
    const k = nl * LIGHT.intensity;
    return add(scale(cd, k / Math.PI), scale(F, k * (nl > 0 ? lobe : 0)));
  };
}

describe("brdf 'three': MeshPhongMaterial's maths, and Phong's lobe given the same treatment", () => {
  for (const model of ['blinn', 'phong'] as const) {
    it(`specularModel '${model}' against the formula written out`, async () => {
      const s = spec(model);
      const { pixels } = await h.call<{ pixels: EncodedPixels }>('renderLighting', s);
      const c = compare(decodePixels(pixels), surfaceReference(s, shade(model)), 2);
      expect(c.compared).toBeGreaterThan(8000);
      expect(c.range).toBeGreaterThan(30);
      expect(c.withinFraction, `within 2/255 (worst ${c.worst}/255)`).toBeGreaterThanOrEqual(0.99);
      // measured: worst 1/255 for both models
      expect(c.worst, 'worst pixel, /255').toBeLessThanOrEqual(2);
    });
  }
});
