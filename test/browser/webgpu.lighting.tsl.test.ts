// The TSL lighting functions (shading-lab/tsl) against the same TypeScript twins as their GLSL
// siblings: each function evaluated on the GPU for 512 random inputs, on WebGPURenderer's WebGL2
// backend (forceWebGL) and on native WebGPU.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, type HarnessPage } from './harness/page';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';
import { LIGHTS_PER_CASE, TSL_CASES } from './webgpu/kit/tslCases';
import { mulberry32 } from '../shared/random';
import { decodePixels, type EncodedPixels } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';
import { fiveLightScene } from '../../tools/page/fiveLightScene';

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

const COUNT = 512;
// float32 on the GPU against float64 in the twin: |gpu − twin| ≤ ABS + REL·|twin|. Measured worst,
// |gpu − twin| / max(1, |twin|), on SwiftShader: 1.1e-5 (slSpecularTerm 'phong', p up to 100), the
// same on both backends; printed as FIGURE lines.
const ABS = 2e-5;
const REL = 5e-5;

describe.each(BACKENDS)('the TSL lighting functions on WebGPURenderer (%s backend)', (backend) => {
  it.each(Object.keys(TSL_CASES))('%s matches its twin', async (name) => {
    const rand = mulberry32(0x5eed + name.length * 7919 + name.charCodeAt(2));
    const cases = Array.from({ length: COUNT }, () => TSL_CASES[name](rand));
    const slotCount = cases[0].slots.length;
    const slots = Array.from({ length: slotCount }, (_, k) => cases.flatMap((c) => c.slots[k]));
    // cases with lights of their own: case i's from light i·LIGHTS_PER_CASE of one texture
    const data = cases[0].data ? cases.flatMap((c) => c.data!) : undefined;
    const result = await h.call<{ values: number[]; webgpu: boolean }>('evalTslLighting', { backend, name, count: COUNT, slots, data, lightsPerCase: data ? LIGHTS_PER_CASE : 0 });
    expect(result.webgpu, 'the backend three used').toBe(backend === 'webgpu');
    let worst = 0;
    let spread = 0;
    let failures = 0;
    cases.forEach((c, i) => {
      c.expected.forEach((want, ch) => {
        const got = result.values[i * 4 + ch];
        const err = Math.abs(got - want);
        worst = Math.max(worst, err / Math.max(1, Math.abs(want)));
        spread = Math.max(spread, Math.abs(want - cases[0].expected[ch]));
        if (!(err <= ABS + REL * Math.abs(want))) failures++;
      });
    });
    console.log('FIGURE', backend, name, 'worst relative error', worst.toExponential(2));
    expect(spread, 'the twin’s values are not all the same').toBeGreaterThan(1e-3);
    expect(failures, `cases off their twin (worst relative error ${worst.toExponential(2)})`).toBe(0);
  });
});

// The docs' example (docs/webgpu.md): a user's MeshBasicNodeMaterial from slLambert and slBlinnSpecular,
// against PhongModelNodeMaterial with the same maths (c_s white, no ambient light).
describe.each(BACKENDS)('the docs’ TSL example (%s backend)', (backend) => {
  it('draws what PhongModelNodeMaterial draws for one directional light', async () => {
    const base = fiveLightScene({ diffuse: 0xc8743a, ambient: 0x000000, specular: 0xffffff, shininess: 40 });
    const spec = { ...base, lights: base.lights.filter((l) => l.kind === 'directional') };
    const ours = decodePixels(await h.call<EncodedPixels>('renderDocsTslExample', { backend, spec }));
    const material = decodePixels(await h.call<EncodedPixels>('renderNodePhong', { backend, spec }));
    const s = pixelStats(ours, material);
    expect(s.coverage).toBeGreaterThan(0.3);
    expect(s.max, formatStats(s)).toBeLessThanOrEqual(1);
  });
});
