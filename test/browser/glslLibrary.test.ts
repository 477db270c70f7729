// The GLSL library without our materials: a user's own THREE.ShaderMaterial that includes
// <sl_lambert> and <sl_blinnSpecular> (the README's example) against the twins evaluated at
// the pixels, and against PhongModelMaterial in the same configuration; and every chunk
// compiled on its own in a plain ShaderMaterial.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { compare, diffImages } from './lighting/compare';
import { fragmentReference } from './lighting/reference';
import type { LightingSceneSpec } from '../../tools/page/lightingScene';
import { GLSL_SOURCES } from '../../src/materials/glslSources';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

// As the lighting tests: within 2/255 on ≥ 99% of the sphere's interior, no pixel past 2/255
// (measured: every pixel within 2/255, worst 2). Against PhongModelMaterial: worst 1/255 (measured:
// 1/255, on 5 of 65536 pixels).
const spec: LightingSceneSpec = {
  size: 256,
  geometry: { kind: 'sphere', widthSegments: 160, heightSegments: 120 },
  camera: { position: [0.4, 0.3, 3.2], target: [0, 0, 0], fov: 45 },
  lights: [
    { kind: 'directional', color: 0xffffff, intensity: 1, position: [3, 4, 5], target: [0, 0, 0] },
    { kind: 'ambient', color: 0x808080, intensity: 0.5 },
  ],
  material: { diffuse: 0xc8743a, ambient: 0x3355aa, specular: 0xffffff, shininess: 40 },
};

describe('a ShaderMaterial of your own, from the library’s chunks', () => {
  it('draws c_a·l_a + c_light·(slLambert·c_d + slBlinnSpecular·c_s) as the twins compute it', async () => {
    const pixels = decodePixels(await h.call<EncodedPixels>('renderUserShader', spec));
    const c = compare(pixels, fragmentReference(spec), 2);
    expect(c.compared, 'enough interior pixels to judge').toBeGreaterThan(15000);
    expect(c.range, 'the reference image is not flat').toBeGreaterThan(30);
    expect(c.withinFraction, `within 2/255 (worst ${c.worst}/255)`).toBeGreaterThanOrEqual(0.99);
    expect(c.worst, 'worst pixel, /255').toBeLessThanOrEqual(2);
  });

  it('draws what PhongModelMaterial draws in the same configuration', async () => {
    const ours = decodePixels(await h.call<EncodedPixels>('renderUserShader', spec));
    const material = decodePixels((await h.call<{ pixels: EncodedPixels }>('renderLighting', spec)).pixels);
    const d = diffImages(ours, material);
    expect(d.fractionOver(0), 'pixels that differ at all').toBeLessThanOrEqual(0.01);
    expect(d.max).toBeLessThanOrEqual(1);
  });
});

// What a material declares before a chunk that reads it (see MATERIAL_PROVIDED in
// test/unit/glslLibrary.test.ts): the lights' uniforms and the shadow factors; three's chunks
// for the functions of three it calls.
const LIGHTS = `#include <common>
#include <bsdfs>
#include <lights_pars_begin>
uniform vec3 slAmbientLight;
uniform mat3 slHemisphereGradient;
uniform vec3 slProbeQuadratic[ 6 ];
uniform highp sampler2D slLightData;
uniform int slLightCount;
float slShadowOf(int slot) { return 1.0; }`;
const NEEDS_LIGHTS = ['probeIrradiance', 'phongLightSlot', 'phongSceneLights'];

describe('every chunk', () => {
  it('compiles on its own in a plain ShaderMaterial (the lighting-scene ones after the uniforms they read)', async () => {
    const chunks = Object.keys(GLSL_SOURCES).map((name) => `sl_${name}`);
    const preludes = Object.fromEntries(NEEDS_LIGHTS.map((n) => [`sl_${n}`, LIGHTS]));
    const failed = await h.call<{ chunk: string; log: string }[]>('compileChunks', { chunks, preludes });
    expect(failed).toEqual([]);
  });
});
