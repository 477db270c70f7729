// bakePattern on the GPU: the coarsest level shows the pattern's mean colour, level 0
// the pattern itself (each texel its exact box average), as the pattern twins say.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { Color } from 'three';
import { patternColor, patternCoverage, patternMean, patternPoint, type PatternName } from '../../src/reference/pattern/coverage';
import { linearToSRGB, toSRGB8 } from '../../src/reference/output';
import type { Vec3 } from '../../src/reference/vec3';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

const color1 = '#f2b233';
const color2 = '#1f3a66';
const lin = (c: string) => new Color(c).toArray() as unknown as Vec3;
const SIZE = 64;

describe('a baked pattern on the GPU', () => {
  for (const pattern of ['stripes', 'checker', 'grid', 'dots'] as PatternName[]) {
    const options = { pattern, color1, color2, frequency: 8, width: 0.35 };

    it(`${pattern}: the coarsest level is the pattern's mean colour within 1/255`, async () => {
      const p = decodePixels(await h.call<EncodedPixels>('textureBakedQuad', { width: 8, height: 8, pattern: options, size: SIZE, level: Math.log2(SIZE) }));
      const mean = toSRGB8(patternColor(lin(color1), lin(color2), patternMean(pattern, 0.35)));
      let err = 0;
      for (let k = 0; k < 64; k++) for (let c = 0; c < 3; c++) err = Math.max(err, Math.abs(p.data[k * 4 + c] - mean[c]));
      expect(err).toBeLessThanOrEqual(1);
    });

    it(`${pattern}: level 0 matches the analytic pattern, texel for texel`, async () => {
      const p = decodePixels(await h.call<EncodedPixels>('textureBakedQuad', { width: SIZE, height: SIZE, pattern: options, size: SIZE, level: 0 }));
      const params = { pattern, antialias: 'box' as const, frequency: 8, width: 0.35, blur: 0, samples: 1 };
      const ts = 1 / SIZE;
      let err = 0;
      let solid = 0;
      for (let row = 0; row < SIZE; row++) {
        for (let x = 0; x < SIZE; x++) {
          const y = SIZE - 1 - row;
          const uv: [number, number] = [(x + 0.5) * ts, (y + 0.5) * ts];
          const cov = patternCoverage(params, uv, [ts, 0], [0, ts]);
          const expected = patternColor(lin(color1), lin(color2), cov).map((v) => linearToSRGB(v) * 255);
          for (let c = 0; c < 3; c++) err = Math.max(err, Math.abs(p.data[(row * SIZE + x) * 4 + c] - expected[c]));
          // Away from edges the texel is the point-sampled pattern itself.
          if (cov === 0 || cov === 1) {
            solid++;
            expect(cov).toBe(patternPoint(pattern, uv, 8, 0.35));
          }
        }
      }
      expect(solid).toBeGreaterThan(SIZE * SIZE * 0.2);
      expect(err).toBeLessThanOrEqual(1);
    });
  }
});
