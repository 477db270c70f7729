// The texture twins on their own: wrap, nearest and bilinear sampling, the LOD formula,
// level selection, the sampling twins, the box mip chain, and the level palette shared with the GLSL.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  boxDownsample,
  boxMipChain,
  imageFromFunction,
  LEVEL_COLORS,
  levelColor,
  linearMipLevels,
  maxMipLevel,
  mipLevelFromGradients,
  nearestMipLevel,
  sampleBilinear,
  sampleBias,
  sampleGrad,
  sampleLevel,
  sampleNearest,
  wrapTexel,
} from '../../src/reference/texture/index';
import { mix } from '../../src/reference/vec3';
import { mipColorChain } from '../../src/textures/mipColors';

const ramp = imageFromFunction(4, 1, (_u, _v, i) => [i / 3, 0, 0]);

describe('wrapTexel', () => {
  it('repeat tiles, clamp holds the edge, mirror flips every other copy', () => {
    const idx = [-5, -4, -1, 0, 3, 4, 5, 7, 8, 11];
    expect(idx.map((i) => wrapTexel(i, 4, 'repeat'))).toEqual([3, 0, 3, 0, 3, 0, 1, 3, 0, 3]);
    expect(idx.map((i) => wrapTexel(i, 4, 'clamp'))).toEqual([0, 0, 0, 0, 3, 3, 3, 3, 3, 3]);
    expect(idx.map((i) => wrapTexel(i, 4, 'mirror'))).toEqual([3, 3, 0, 0, 3, 3, 2, 0, 0, 3]);
  });
});

describe('sampleNearest and sampleBilinear', () => {
  it('nearest takes the texel containing uv', () => {
    expect(sampleNearest(ramp, 0.3, 0.5, 'clamp')[0]).toBeCloseTo(1 / 3);
    expect(sampleNearest(ramp, 1.1, 0.5, 'repeat')[0]).toBeCloseTo(0);
    expect(sampleNearest(ramp, 1.1, 0.5, 'mirror')[0]).toBeCloseTo(1);
  });
  it('bilinear is exact at texel centres and halfway between them', () => {
    expect(sampleBilinear(ramp, 1.5 / 4, 0.5, 'clamp')[0]).toBeCloseTo(1 / 3);
    expect(sampleBilinear(ramp, 2 / 4, 0.5, 'clamp')[0]).toBeCloseTo(0.5);
  });
  it('a repeat seam blends the last texel with the first; clamp does not', () => {
    expect(sampleBilinear(ramp, 0, 0.5, 'repeat')[0]).toBeCloseTo(0.5);
    expect(sampleBilinear(ramp, 0, 0.5, 'clamp')[0]).toBeCloseTo(0);
    expect(sampleBilinear(ramp, 0, 0.5, 'mirror')[0]).toBeCloseTo(0);
  });
});

describe('the LOD formula and level selection', () => {
  it('λ = log2 of the longer footprint side in texels', () => {
    expect(mipLevelFromGradients([1 / 16, 0], [0, 1 / 16], [64, 64])).toBeCloseTo(2);
    expect(mipLevelFromGradients([4 / 16, 0], [0, 1 / 16], [64, 64])).toBeCloseTo(4);
    expect(mipLevelFromGradients([3 / 64, 4 / 64], [0, 0], [64, 64])).toBeCloseTo(Math.log2(5));
    expect(mipLevelFromGradients([1 / 128, 0], [0, 1 / 128], [64, 64])).toBeCloseTo(-1);
  });
  it('nearest-mipmap rounds λ (halves go down), linear-mipmap blends floor and floor + 1', () => {
    expect([0, 0.5, 0.51, 1.49, 1.5, 1.51, 7.9].map((l) => nearestMipLevel(l, 6))).toEqual([0, 0, 1, 1, 1, 2, 6]);
    expect(linearMipLevels(2.25, 6)).toEqual({ lower: 2, upper: 3, t: 0.25 });
    expect(linearMipLevels(-1, 6)).toEqual({ lower: 0, upper: 1, t: 0 });
    expect(linearMipLevels(9, 6)).toEqual({ lower: 6, upper: 6, t: 0 });
  });
  it('a full chain ends at floor(log2(max side))', () => {
    expect(maxMipLevel(64, 64)).toBe(6);
    expect(maxMipLevel(512, 256)).toBe(9);
    expect(maxMipLevel(1, 1)).toBe(0);
  });
});

describe('boxDownsample and boxMipChain', () => {
  it('each level is the 2×2 average and the chain ends at the mean', () => {
    const img = imageFromFunction(4, 2, (_u, _v, i, j) => [i + 4 * j, 1, 0]);
    const half = boxDownsample(img);
    expect([half.width, half.height]).toEqual([2, 1]);
    expect(half.data[0]).toBeCloseTo((0 + 1 + 4 + 5) / 4);
    const chain = boxMipChain(img);
    expect(chain.map((c) => [c.width, c.height])).toEqual([[4, 2], [2, 1], [1, 1]]);
    expect(chain[2].data[0]).toBeCloseTo(3.5);
  });
  it('refuses sizes where a 2×2 box does not fit', () => {
    expect(() => boxDownsample(imageFromFunction(3, 2, () => [0, 0, 0]))).toThrow(/power-of-two/);
  });
});

describe('levelColor and the coloured mip chain', () => {
  it('the GLSL palette is the TypeScript palette', () => {
    const glsl = readFileSync(new URL('../../src/glsl/texture/levelColor.glsl', import.meta.url), 'utf8');
    const body = glsl.slice(glsl.indexOf('vec3[12]('));
    const numbers = [...body.matchAll(/vec3\(([^)]*)\)/g)].slice(0, 12).map((m) => m[1].split(',').map(Number));
    expect(numbers).toEqual(LEVEL_COLORS.map((c) => [...c]));
  });
  it('every colour is exact in 8 bits and no two levels share one', () => {
    for (const c of LEVEL_COLORS) for (const x of c) expect(Math.abs(x * 255 - Math.round(x * 255))).toBeLessThan(1e-9);
    expect(new Set(LEVEL_COLORS.map((c) => c.join())).size).toBe(LEVEL_COLORS.length);
  });
  it('fractional levels blend neighbours; out-of-range levels clamp', () => {
    expect(levelColor(2.5)).toEqual(LEVEL_COLORS[2].map((x, k) => (x + LEVEL_COLORS[3][k]) / 2));
    expect(levelColor(-3)).toEqual([...LEVEL_COLORS[0]]);
    expect(levelColor(40)).toEqual([...LEVEL_COLORS[11]]);
  });
  it('mipColorChain has WebGL level sizes down to 1×1, each flat levelColor(k)', () => {
    const chain = mipColorChain(8, 2);
    expect(chain.map((c) => [c.width, c.height])).toEqual([[8, 2], [4, 1], [2, 1], [1, 1]]);
    chain.forEach((c, k) => expect(Array.from(c.data).slice(0, 3)).toEqual(levelColor(k).map((x) => Math.fround(x))));
  });
});

// One function per file, headers, guards, twins: test/unit/glslLibrary.test.ts, for every folder.
describe('the sampling twins: textureLod, texture with a bias, textureGrad on a mip chain', () => {
  // 8×8 chain: level k is flat levelColor(k), so the level read shows in the colour.
  const chain = mipColorChain(8, 8);
  const nearest = { magFilter: 'nearest', minFilter: 'nearestMipmapNearest', wrapS: 'clamp' } as const;
  const at = (k: number) => [...levelColor(k), 1];
  const close = (a: readonly number[], b: readonly number[]) => a.forEach((x, c) => expect(x).toBeCloseTo(b[c], 6)); // the chain holds float32
  it('sampleLevel reads the level asked for; λ ≤ 0 is level 0; a …MipmapLinear filter blends two', () => {
    for (const k of [0, 1, 2, 3]) close(sampleLevel(chain, nearest, [0.3, 0.6], k), at(k));
    close(sampleLevel(chain, nearest, [0.3, 0.6], -2), at(0));
    close(sampleLevel(chain, { ...nearest, minFilter: 'nearestMipmapLinear' }, [0.3, 0.6], 1.25), mix(levelColor(1), levelColor(2), 0.25).concat(1));
    close(sampleLevel(chain, { ...nearest, minFilter: 'linear' }, [0.3, 0.6], 2), at(0)); // no mip-maps: level 0
  });
  it('sampleBias adds to the level of the derivatives; sampleGrad scales them (×2 = one level)', () => {
    const d = 1 / 4; // two texels of the 8² base per pixel: λ = 1
    close(sampleBias(chain, nearest, [0.3, 0.6], [d, 0], [0, d], 0), at(1));
    close(sampleBias(chain, nearest, [0.3, 0.6], [d, 0], [0, d], 1), at(2));
    close(sampleGrad(chain, nearest, [0.3, 0.6], [d, 0], [0, d], 2), at(2));
    close(sampleGrad(chain, nearest, [0.3, 0.6], [d, 0], [0, d], 0.5), at(0));
  });
});
