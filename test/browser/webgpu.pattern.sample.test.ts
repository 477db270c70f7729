// slSampleBias, slSampleLevel and slSampleGrad (src/tsl/texture) against their twins
// (src/reference/texture/sampleLevel.ts) on the coloured mip chain, trilinear, on both of
// WebGPURenderer's backends: the level each pixel reads, from its bias, level or gradient scale.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { sampleBias, sampleGrad, sampleLevel, type SamplerModel } from '../../src/reference/texture/sampleLevel';
import { mipColorChain } from '../../src/textures/mipColors';
import { assertWebGPU, openHarness, type HarnessPage } from './harness/page';
import { mulberry32 } from '../shared/random';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness('/test/browser/webgpu-pattern/index.html');
});
afterAll(async () => h?.close());

const W = 64, H = 32, SIZE = 64;
const chain = mipColorChain(SIZE, SIZE);
const sampler: SamplerModel = { magFilter: 'linear', minFilter: 'linearMipmapLinear', wrapS: 'repeat' };
// Base level λ = log2(64 · 0.09) ≈ 2.53 across, 1.94 down (isotropic rule: the larger, across).
const SCALE: [number, number] = [0.09, 0.06];
const dx: [number, number] = [SCALE[0], 0];
const dy: [number, number] = [0, SCALE[1]];

/**
 * Allowed channel difference. A given level is exact (measured 1.2e-7, float rounding); an
 * estimated one is the hardware's approximation of λ, whose error shows as a blend between two
 * legend colours (≤ 0.8 apart per channel). Measured on SwiftShader, both backends alike:
 * bias 0.0059 (≈ 0.01 of a level), grad 0.0172 (≈ 0.02 of a level: its λ comes from the
 * explicit gradients by another approximation).
 */
const TOL = { slSampleBias: 0.008, slSampleLevel: 1e-5, slSampleGrad: 0.02 };

const CASES = {
  slSampleBias: { range: [-2, 2], twin: (uv: [number, number], v: number) => sampleBias(chain, sampler, uv, dx, dy, v) },
  slSampleLevel: { range: [-1, 7.5], twin: (uv: [number, number], v: number) => sampleLevel(chain, sampler, uv, v) },
  slSampleGrad: { range: [0.1, 12], twin: (uv: [number, number], v: number) => sampleGrad(chain, sampler, uv, dx, dy, v) },
} as const;

async function check(fn: keyof typeof CASES, backend: 'webgl' | 'webgpu') {
  const rand = mulberry32(0xb1a5 + fn.length);
  const [lo, hi] = CASES[fn].range;
  const values = Array.from({ length: W * H }, () => Math.fround(lo + (hi - lo) * rand()));
  const out = await h.call<{ base64: string }>('tslSample', { backend, fn, width: W, height: H, scale: SCALE, size: SIZE, values });
  const got = new Float32Array(Uint8Array.from(Buffer.from(out.base64, 'base64')).buffer);
  let worst = 0;
  const colours = new Set<string>();
  for (let row = 0; row < H; row++) {
    for (let x = 0; x < W; x++) {
      const p = row * W + x;
      const want = CASES[fn].twin([(x + 0.5) * SCALE[0], (row + 0.5) * SCALE[1]], values[p]);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(got[p * 4 + c] - want[c]));
      colours.add(want.slice(0, 3).map((v) => v.toFixed(1)).join());
    }
  }
  expect(colours.size, 'pixels read several levels').toBeGreaterThanOrEqual(5);
  expect(worst, `${fn} on ${backend}: worst channel difference from the twin`).toBeLessThanOrEqual(TOL[fn]);
}

describe('the LOD controls match their twins on WebGPURenderer (forceWebGL)', () => {
  for (const fn of Object.keys(CASES) as (keyof typeof CASES)[]) it(fn, () => check(fn, 'webgl'));
});

describe('the LOD controls match their twins on native WebGPU', () => {
  beforeAll(async () => assertWebGPU(h.page));
  for (const fn of Object.keys(CASES) as (keyof typeof CASES)[]) it(fn, () => check(fn, 'webgpu'));
});
