// bakePattern on the GPU, level by level, against an oracle that shares no code with it: the
// point-sampled patterns written out in test/shared/patternSupersample.ts, averaged over each
// texel's square by brute-force supersampling, in sRGB bytes by three's transfer function
// written out (test/shared/srgb.ts). Each level is drawn one texel a pixel (nearest, explicit LOD).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Color } from 'three';
import { supersampledCoverage, type PatternKind } from '../shared/patternSupersample';
import { srgbByte } from '../shared/srgb';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const color1 = '#f2b233';
const color2 = '#1f3a66';
const c1 = new Color(color1);
const c2 = new Color(color2);
const SIZE = 64;
const F = 8;
const W = 0.35;
// The baked byte is within 1 of the oracle's (two roundings); the sRGB texel's decode and the
// canvas's encode give it back exactly (measured worst: 1/255 in 6 of the 16 cases, 0 in the rest).
const WORST = 1;

const expectedBytes = (coverage: number): number[] => [c2.r + (c1.r - c2.r) * coverage, c2.g + (c1.g - c2.g) * coverage, c2.b + (c1.b - c2.b) * coverage].map(srgbByte);

describe('a baked pattern on the GPU', () => {
  for (const pattern of ['stripes', 'checker', 'grid', 'dots'] as PatternKind[]) {
    for (const level of [0, 2, 4, 6]) {
      const n = SIZE >> level;
      it(`${pattern}, level ${level} (${n}×${n}): every texel its square's average, worst within ${WORST}/255`, async () => {
        const p = decodePixels(await h.call<EncodedPixels>('textureBakedQuad', { width: n, height: n, pattern: { pattern, color1, color2, frequency: F, width: W }, size: SIZE, level }));
        let worst = 0;
        let lo = 255;
        let hi = 0;
        for (let row = 0; row < n; row++) {
          for (let x = 0; x < n; x++) {
            const y = n - 1 - row; // pixel rows run down, v up
            const want = expectedBytes(supersampledCoverage(pattern, F, W, x / n, y / n, 1 / n, 1024 * Math.max(1, F / n)));
            want.forEach((b, c) => {
              worst = Math.max(worst, Math.abs(p.data[(row * n + x) * 4 + c] - b));
              lo = Math.min(lo, b);
              hi = Math.max(hi, b);
            });
          }
        }
        if (level === 0) expect(hi - lo, 'level 0 shows the pattern, not a flat colour').toBeGreaterThan(150);
        expect(worst, 'worst texel, /255').toBeLessThanOrEqual(WORST);
      });
    }
  }
});
