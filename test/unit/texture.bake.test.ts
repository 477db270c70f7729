// bakePattern's levels against the pattern twins: each level the box average over its
// texels (computed, not downsampled), the coarsest the pattern's mean colour.
import { Color } from 'three';
import { describe, expect, it } from 'vitest';
import { bakePattern, bakePatternLevels } from '../../src/textures/bakePattern';
import { PatternMaterial } from '../../src/materials/PatternMaterial';
import { OptionError } from '../../src/params/schema';
import { patternMean, patternColor, patternPoint, PATTERN_NAMES } from '../../src/reference/pattern/coverage';
import { srgbToLinear, toSRGB8 } from '../../src/reference/output';
import type { Vec3 } from '../../src/reference/vec3';

const c1 = new Color('#f2b233');
const c2 = new Color('#1f3a66');
const lin = (c: Color) => c.toArray() as unknown as Vec3;

describe('bakePattern', () => {
  for (const pattern of PATTERN_NAMES) {
    it(`${pattern}: the 1×1 level is the pattern's mean colour within 1/255`, () => {
      const levels = bakePatternLevels({ pattern, frequency: 8, width: 0.3, color1: c1, color2: c2 }, 64);
      expect(levels.map((l) => l.width)).toEqual([64, 32, 16, 8, 4, 2, 1]);
      const top = levels[levels.length - 1].data;
      // The mean by brute force: the point-sampled pattern on a dense grid (independent of the box maths).
      const n = 1024;
      let sum = 0;
      for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) sum += patternPoint(pattern, [(i + 0.5) / n, (j + 0.5) / n], 8, 0.3);
      const mean = toSRGB8(patternColor(lin(c1), lin(c2), sum / (n * n)));
      for (let c = 0; c < 3; c++) expect(Math.abs(top[c] - mean[c])).toBeLessThanOrEqual(1);
      // Periodic patterns: also the closed-form mean of the pattern twins.
      if (pattern !== 'rings') {
        const closed = toSRGB8(patternColor(lin(c1), lin(c2), patternMean(pattern, 0.3)));
        expect(top.slice(0, 3)).toEqual(Uint8Array.from(closed));
      }
    });
  }

  it('each level is box-filtered, not the 2×2 average of the rounded level above (same in linear up to rounding)', () => {
    const levels = bakePatternLevels({ pattern: 'stripes', frequency: 4, width: 0.5 }, 16);
    // level 1 texel 0 = average of the level-0 texels under it (both exact box averages, so they agree).
    const l0 = levels[0].data;
    const l1 = levels[1].data;
    const avg = [0, 1, 2].map((c) => (srgbToLinear(l0[c] / 255) + srgbToLinear(l0[4 + c] / 255) + srgbToLinear(l0[16 * 4 + c] / 255) + srgbToLinear(l0[17 * 4 + c] / 255)) / 4);
    for (let c = 0; c < 3; c++) expect(Math.abs(srgbToLinear(l1[c] / 255) - avg[c])).toBeLessThan(0.01);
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
