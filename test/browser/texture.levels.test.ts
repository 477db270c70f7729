// Which mip level the hardware reads — bias, explicit level, scaled gradients — seen
// through the coloured mip chain, and the shader's own estimate of the level (heat
// map), against the LOD formula and level selection of src/reference/texture.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { levelColor, linearMipLevels, maxMipLevel, mipLevelFromGradients, nearestMipLevel } from '../../src/reference/texture/index';
import { toSRGB8 } from '../../src/reference/output';
import { mix, type Vec3 } from '../../src/reference/vec3';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage, type Pixels } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const quad = async (args: unknown) => decodePixels(await h.call<EncodedPixels>('textureQuad', args));

/** Largest |GPU − expected| in /255 over the pixels (all, or those `where` keeps); expected is 8-bit sRGB. */
function maxError(p: Pixels, expected: Vec3, where: (px: number[]) => boolean = () => true): { err: number; n: number } {
  let err = 0;
  let n = 0;
  for (let k = 0; k < p.width * p.height; k++) {
    const px = [p.data[k * 4], p.data[k * 4 + 1], p.data[k * 4 + 2]];
    if (!where(px)) continue;
    n++;
    for (let c = 0; c < 3; c++) err = Math.max(err, Math.abs(px[c] - expected[c]));
  }
  return { err, n };
}

// A fixed view: the 64² chain on a 16² canvas-filling quad, uv' = uv · repeat. Every pixel
// steps uv by repeat/16, so the derivatives are exact and λ is the same everywhere.
const S = 64;
const N = 16;
const lastLevel = maxMipLevel(S, S);
const lambdaOf = (repeat: [number, number]) => mipLevelFromGradients([repeat[0] / N, 0], [0, repeat[1] / N], [S, S]);
const chainQuad = (material: object, repeat: [number, number] = [1, 1]) =>
  quad({ width: N, height: N, texture: { kind: 'mipColors', width: S }, transform: { repeat }, material: { minFilter: 'nearestMipmapNearest', ...material } });
// What a pixel shows when level k is read: the chain's colour, sRGB-encoded by the output.
const shown = (k: number) => toSRGB8(levelColor(k));

describe('bias shifts the level the hardware picks (texture(map, uv, bias))', () => {
  for (const repeat of [[1, 1], [2, 2], [4, 1]] as [number, number][]) {
    const lambda = lambdaOf(repeat);
    for (const bias of [0, 1, -1]) {
      it(`λ = ${lambda}, bias ${bias > 0 ? '+' : ''}${bias}: every pixel shows level ${nearestMipLevel(lambda + bias, lastLevel)}`, async () => {
        const p = await chainQuad({ lod: 'auto', bias }, repeat);
        expect(maxError(p, shown(nearestMipLevel(lambda + bias, lastLevel))).err).toBeLessThanOrEqual(0);
      });
    }
  }

  it('bias +1 is exactly the next coarser level and −1 the finer one, compared to bias 0', async () => {
    const base = nearestMipLevel(lambdaOf([1, 1]), lastLevel);
    const [p0, up, down] = await Promise.all([chainQuad({ bias: 0 }), chainQuad({ bias: 1 }), chainQuad({ bias: -1 })]);
    expect(maxError(p0, shown(base)).err).toBe(0);
    expect(maxError(up, shown(base + 1)).err).toBe(0);
    expect(maxError(down, shown(base - 1)).err).toBe(0);
  });

  it('with trilinear filtering a half bias blends the two levels half and half', async () => {
    const lambda = lambdaOf([1, 1]) + 0.5;
    const { lower, upper, t } = linearMipLevels(lambda, lastLevel);
    const p = await chainQuad({ lod: 'auto', bias: 0.5, minFilter: 'linearMipmapLinear' });
    expect(maxError(p, toSRGB8(mix(levelColor(lower), levelColor(upper), t))).err).toBeLessThanOrEqual(1);
  });
});

describe("'level' reads the requested level everywhere (textureLod)", () => {
  for (const level of [0, 1, 3, 6]) {
    it(`level ${level} on a plane at a grazing angle: every plane pixel shows level ${level}`, async () => {
      const p = decodePixels(
        await h.call<EncodedPixels>('texturePlane', { width: 96, height: 64, texture: { kind: 'mipColors', width: S }, material: { minFilter: 'nearestMipmapNearest', lod: 'level', level } }),
      );
      const { err, n } = maxError(p, shown(level), (px) => px[0] + px[1] + px[2] > 0);
      expect(n).toBeGreaterThan(p.width * p.height * 0.3); // the plane fills the lower part of the view
      expect(err).toBe(0);
    });
  }

  it('a fractional level blends two levels with a …MipmapLinear filter', async () => {
    const p = await chainQuad({ lod: 'level', level: 2.25, minFilter: 'linearMipmapLinear' });
    expect(maxError(p, toSRGB8(mix(levelColor(2), levelColor(3), 0.25))).err).toBeLessThanOrEqual(1);
  });
});

describe("'grad' scales the derivatives (textureGrad)", () => {
  for (const gradScale of [1, 2, 0.5, 4]) {
    it(`gradScale ${gradScale} reads level ${nearestMipLevel(lambdaOf([1, 1]) + Math.log2(gradScale), lastLevel)}`, async () => {
      const lambda = mipLevelFromGradients([gradScale / N, 0], [0, gradScale / N], [S, S]);
      const p = await chainQuad({ lod: 'grad', gradScale });
      expect(maxError(p, shown(nearestMipLevel(lambda, lastLevel))).err).toBe(0);
    });
  }
});

describe('the heat map of the level estimated from derivatives', () => {
  const cases: { name: string; material: object; repeat: [number, number]; lambda: number }[] = [
    { name: 'auto', material: { lod: 'auto' }, repeat: [1, 1], lambda: lambdaOf([1, 1]) },
    { name: 'auto, bias 0.5', material: { lod: 'auto', bias: 0.5 }, repeat: [1, 1], lambda: lambdaOf([1, 1]) + 0.5 },
    { name: 'auto, anisotropic view (the longer axis wins)', material: { lod: 'auto' }, repeat: [3, 1], lambda: lambdaOf([3, 1]) },
    { name: 'auto, magnified (clamped to level 0)', material: { lod: 'auto' }, repeat: [0.125, 0.125], lambda: lambdaOf([0.125, 0.125]) },
    { name: 'grad ×3', material: { lod: 'grad', gradScale: 3 }, repeat: [1, 1], lambda: lambdaOf([3, 3]) },
    { name: 'level 4.5', material: { lod: 'level', level: 4.5 }, repeat: [1, 1], lambda: 4.5 },
    { name: 'level beyond the chain (clamped to its last level)', material: { lod: 'level', level: 9 }, repeat: [1, 1], lambda: 9 },
  ];
  for (const c of cases) {
    it(`${c.name}: levelColor(λ) everywhere`, async () => {
      const p = await chainQuad({ ...c.material, display: 'level' }, c.repeat);
      const lambda = Math.min(Math.max(c.lambda, 0), lastLevel);
      expect(maxError(p, toSRGB8(levelColor(lambda))).err).toBeLessThanOrEqual(1);
    });
  }
});

describe("display 'mipColors' shows the levels any map would be read at", () => {
  it('a checkerboard map shows the same picture as the coloured chain itself, at every bias', async () => {
    for (const bias of [-1, 0, 1.4]) {
      const own = await chainQuad({ bias });
      const viaChecker = await quad({ width: N, height: N, texture: { kind: 'checker', size: S, checks: 8 }, material: { minFilter: 'nearestMipmapNearest', bias, display: 'mipColors' } });
      expect(Buffer.from(viaChecker.data).equals(Buffer.from(own.data))).toBe(true);
    }
  });
});
