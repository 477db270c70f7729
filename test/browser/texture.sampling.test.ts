// Magnification filters, wrap modes, texture.matrix and GPU-generated mip-maps against
// the TypeScript models of the sampler (src/reference/texture). Data textures
// (NoColorSpace) rendered with linear output, so a pixel's byte is the sampled value.
import { Matrix3 } from 'three';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { boxMipChain, fromBytes, sampleBilinear, sampleNearest, type TexImage, type WrapMode } from '../../src/reference/texture/index';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

/** Deterministic texel bytes (a small LCG), alpha 255. */
function randomBytes(width: number, height: number, seed: number): number[] {
  let s = seed;
  const next = () => ((s = (s * 1664525 + 1013904223) >>> 0), s >>> 24);
  const out: number[] = [];
  for (let k = 0; k < width * height; k++) out.push(next(), next(), next(), 255);
  return out;
}

/** Largest |GPU − expected| in /255 over all pixels; expected(u, v) gives 0..1 values at the pixel's uv. */
function maxError(p: Pixels, expected: (x: number, y: number) => readonly number[]): number {
  let worst = 0;
  for (let row = 0; row < p.height; row++) {
    const y = p.height - 1 - row; // pixels come top row first; y counts from the bottom like uv
    for (let x = 0; x < p.width; x++) {
      const e = expected(x, y);
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(p.data[(row * p.width + x) * 4 + c] - e[c] * 255));
    }
  }
  return worst;
}

const quad = async (args: unknown) => decodePixels(await h.call<EncodedPixels>('textureQuad', args));

describe('magnification: nearest against linear between texel centres', () => {
  const W = 4;
  const bytes = randomBytes(W, W, 7);
  const img = fromBytes(W, W, bytes);
  const N = 32; // 8 pixels per texel: pixel centres fall between texel centres at 16 offsets
  for (const filter of ['nearest', 'linear'] as const) {
    it(`${filter}: every pixel is what the ${filter} model predicts`, async () => {
      const p = await quad({
        width: N,
        height: N,
        output: 'linear',
        texture: { kind: 'bytes', width: W, height: W, bytes },
        material: { magFilter: filter, minFilter: filter, wrap: 'clamp' },
      });
      const model = filter === 'nearest' ? sampleNearest : sampleBilinear;
      const err = maxError(p, (x, y) => model(img, (x + 0.5) / N, (y + 0.5) / N, 'clamp'));
      // nearest: the stored byte itself; linear: the weights' rounding and the output's 8-bit rounding.
      expect(err).toBeLessThanOrEqual(filter === 'nearest' ? 0.5 : 1);
    });
  }
});

describe('wrap modes at uv outside [0, 1], through texture.matrix', () => {
  const W = 4;
  const bytes = randomBytes(W, W, 99);
  const img = fromBytes(W, W, bytes);
  const N = 48; // 3 pixels per texel: no pixel centre on a texel edge, where nearest is a coin toss
  // uv' = M · (uv, 1) with three's own matrix for offset −1.5, repeat 4 (uv' spans −1.5 … 2.5).
  const transform = { offset: [-1.5, -1.25] as [number, number], repeat: [4, 4] as [number, number], rotation: 0, center: [0, 0] as [number, number] };
  const m = new Matrix3().setUvTransform(-1.5, -1.25, 4, 4, 0, 0, 0).elements;
  const uvOf = (x: number, y: number): [number, number] => {
    const u = (x + 0.5) / N;
    const v = (y + 0.5) / N;
    return [m[0] * u + m[3] * v + m[6], m[1] * u + m[4] * v + m[7]];
  };
  for (const wrap of ['clamp', 'repeat', 'mirror'] as WrapMode[]) {
    for (const filter of ['nearest', 'linear'] as const) {
      it(`${wrap}, ${filter}`, async () => {
        const p = await quad({
          width: N,
          height: N,
          output: 'linear',
          transform,
          texture: { kind: 'bytes', width: W, height: W, bytes },
          material: { magFilter: filter, minFilter: filter, wrap },
        });
        const model = filter === 'nearest' ? sampleNearest : sampleBilinear;
        const err = maxError(p, (x, y) => model(img, ...uvOf(x, y), wrap));
        expect(err).toBeLessThanOrEqual(filter === 'nearest' ? 0.5 : 1);
      });
    }
  }

  it('rotation and centre are honoured too (texture.matrix, not just offset/repeat)', async () => {
    const rot = { offset: [0.1, -0.2] as [number, number], repeat: [1.5, 2] as [number, number], rotation: 0.7, center: [0.5, 0.5] as [number, number] };
    const r = new Matrix3().setUvTransform(0.1, -0.2, 1.5, 2, 0.7, 0.5, 0.5).elements;
    const p = await quad({ width: N, height: N, output: 'linear', transform: rot, texture: { kind: 'bytes', width: W, height: W, bytes }, material: { magFilter: 'nearest', minFilter: 'nearest', wrap: 'repeat' } });
    const err = maxError(p, (x, y) => {
      const u = (x + 0.5) / N;
      const v = (y + 0.5) / N;
      return sampleNearest(img, r[0] * u + r[3] * v + r[6], r[1] * u + r[4] * v + r[7], 'repeat');
    });
    expect(err).toBeLessThanOrEqual(0.5);
  });
});

describe('GPU-generated mip-maps are the box-filtered chain', () => {
  const W = 16;
  const bytes = randomBytes(W, W, 3);
  const chain: TexImage[] = boxMipChain(fromBytes(W, W, bytes));
  for (const level of [1, 2, 3, 4]) {
    it(`level ${level} (textureLod, nearest) matches the 2×2 box average of level ${level - 1}`, async () => {
      const N = 16;
      const p = await quad({
        width: N,
        height: N,
        output: 'linear',
        texture: { kind: 'bytes', width: W, height: W, bytes, mipmaps: 'generate' },
        material: { magFilter: 'nearest', minFilter: 'nearestMipmapNearest', wrap: 'clamp', lod: 'level', level },
      });
      const err = maxError(p, (x, y) => sampleNearest(chain[level], (x + 0.5) / N, (y + 0.5) / N, 'clamp'));
      // The GPU stores each level in 8 bits (the chain here is exact): rounding, plus the output's.
      expect(err).toBeLessThanOrEqual(1.5);
    });
  }
});
