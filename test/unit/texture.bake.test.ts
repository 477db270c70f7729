// bakePattern's levels against an oracle that shares no code with it: the point-sampled
// patterns as the lecture defines them, written out in test/shared/patternSupersample.ts,
// averaged over each texel's square by brute-force supersampling (a Fibonacci lattice of
// ≥ 1024 samples a texel, more where a texel spans several cells), mixed in linear RGB by
// three's Color and stored as three's sRGB transfer function says (test/shared/srgb.ts).
import { Color } from 'three';
import { describe, expect, it } from 'vitest';
import { bakePattern, bakePatternLevels, type BakedLevel } from '../../src/textures/bakePattern';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { OptionError } from '../../src/params/schema';
import { supersampledCoverage, type PatternKind } from '../shared/patternSupersample';
import { decodeSrgb, srgbByte } from '../shared/srgb';

const c1 = new Color('#f2b233');
const c2 = new Color('#1f3a66');
const F = 8;
const W = 0.35;

/** The sRGB bytes of a coverage of color1, as the oracle states them. */
const expectedBytes = (coverage: number): number[] => [c2.r + (c1.r - c2.r) * coverage, c2.g + (c1.g - c2.g) * coverage, c2.b + (c1.b - c2.b) * coverage].map(srgbByte);

/** Each texel's largest channel difference to the supersampled integral, /255. */
function texelErrors(pattern: PatternKind, level: BakedLevel): { i: number; j: number; d: number }[] {
  const n = level.width;
  const out: { i: number; j: number; d: number }[] = [];
  for (let j = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const want = expectedBytes(supersampledCoverage(pattern, F, W, i / n, j / n, 1 / n, 1024 * Math.max(1, F / n)));
      out.push({ i, j, d: Math.max(...want.map((b, c) => Math.abs(level.data[(j * n + i) * 4 + c] - b))) });
    }
  }
  return out;
}

// The closed-form means of the point-sampled patterns over a period (rings: over the unit square, ≈ w).
const MEAN: Record<PatternKind, number> = { stripes: W, checker: 0.5, grid: 1 - (1 - W) ** 2, dots: (Math.PI * W * W) / 4, rings: W };

describe('bakePattern', () => {
  // Every texel of every level: the 8-bit rounding of two exact values differs by at most 1
  // (measured: 1 for stripes, grid and dots, 0 for checker).
  for (const pattern of ['stripes', 'checker', 'grid', 'dots'] as const) {
    it(`${pattern}: every texel of every level is its square's average, within 1/255 (worst texel)`, () => {
      const levels = bakePatternLevels({ pattern, frequency: F, width: W, color1: c1, color2: c2 }, 64);
      expect(levels.map((l) => l.width)).toEqual([64, 32, 16, 8, 4, 2, 1]);
      for (const level of levels) {
        const errors = texelErrors(pattern, level);
        const worst = errors.reduce((m, e) => Math.max(m, e.d), 0);
        expect(worst, `level ${level.width}×${level.width}: worst texel /255`).toBeLessThanOrEqual(1);
      }
    });
  }

  // Rings: the 'box' filter follows the ring across the texel as a straight band (the
  // footprint projected on the radial direction), so it is exact where the rings are
  // nearly straight over a texel and not at the centre, where they curve within one.
  // Measured: worst 18/255, at the 16×16 level's texels touching the centre; elsewhere 5/255
  // (the 8×8 level, a ring period to a texel). The 2×2 and 1×1 levels are the mean (below).
  it('rings: within 5/255 away from the centre, within 18/255 in the texels by it', () => {
    const levels = bakePatternLevels({ pattern: 'rings', frequency: F, width: W, color1: c1, color2: c2 }, 64);
    let nearWorst = 0;
    let farWorst = 0;
    for (const level of levels.slice(0, -2)) {
      const n = level.width;
      for (const { i, j, d } of texelErrors('rings', level)) {
        // the 4 × 4 texels around the centre (uv ½, ½: a corner between four texels)
        const near = Math.abs(i + 0.5 - n / 2) < 2 && Math.abs(j + 0.5 - n / 2) < 2;
        if (near) nearWorst = Math.max(nearWorst, d);
        else farWorst = Math.max(farWorst, d);
      }
    }
    expect(farWorst, 'worst texel away from the centre, /255').toBeLessThanOrEqual(5);
    expect(nearWorst, 'worst texel by the centre, /255').toBeLessThanOrEqual(18);
  });

  for (const pattern of ['stripes', 'checker', 'grid', 'dots', 'rings'] as const) {
    it(`${pattern}: the 1×1 level is the pattern's mean colour within 1/255`, () => {
      const levels = bakePatternLevels({ pattern, frequency: F, width: W, color1: c1, color2: c2 }, 64);
      const top = Array.from(levels[levels.length - 1].data.slice(0, 3));
      // The mean by brute force over the whole square, and (periodic patterns) in closed form.
      const brute = expectedBytes(supersampledCoverage(pattern, F, W, 0, 0, 1, 1 << 18));
      top.forEach((b, c) => expect(Math.abs(b - brute[c]), `channel ${c}`).toBeLessThanOrEqual(1));
      if (pattern !== 'rings') expectedBytes(MEAN[pattern]).forEach((b, c) => expect(Math.abs(top[c] - b)).toBeLessThanOrEqual(1));
    });
  }

  it('each level is box-filtered, not the 2×2 average of the rounded level above (same in linear up to rounding)', () => {
    const levels = bakePatternLevels({ pattern: 'stripes', frequency: 4, width: 0.5 }, 16);
    // level 1 texel 0 = average of the level-0 texels under it (both exact box averages, so they agree).
    const l0 = levels[0].data;
    const l1 = levels[1].data;
    const avg = [0, 1, 2].map((c) => (decodeSrgb(l0[c] / 255) + decodeSrgb(l0[4 + c] / 255) + decodeSrgb(l0[16 * 4 + c] / 255) + decodeSrgb(l0[17 * 4 + c] / 255)) / 4);
    for (let c = 0; c < 3; c++) expect(Math.abs(decodeSrgb(l1[c] / 255) - avg[c])).toBeLessThan(0.01);
  });

  it('takes a PatternMaterial as its source', () => {
    const m = new PatternMaterial({ pattern: 'checker', frequency: 4 });
    const a = bakePatternLevels(m, 8);
    const b = bakePatternLevels({ pattern: 'checker', frequency: 4 }, 8);
    expect(Buffer.from(a[0].data).equals(Buffer.from(b[0].data))).toBe(true);
  });

  it('is an explicit, sRGB, repeating mip chain', () => {
    const t = bakePattern({ pattern: 'dots' }, 32);
    expect(t.mipmaps.length).toBe(6);
    expect(t.generateMipmaps).toBe(false);
    expect(t.colorSpace).toBe('srgb');
  });

  it('bad sizes and options are refused by name', () => {
    expect(() => bakePattern({}, 300)).toThrow(OptionError);
    expect(() => bakePattern({}, 300)).toThrow(/"size" got 300; allowed: a power of two/);
    expect(() => bakePattern({ pattern: 'waves' }, 16)).toThrow(/"pattern" got "waves"/);
    expect(() => bakePattern({ frequncy: 3 } as never, 16)).toThrow(/"frequncy"/);
  });
});
