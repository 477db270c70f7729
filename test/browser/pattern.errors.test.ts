// The error targets at two fixed views of a grazing plane, against the ground truth
// (PatternGroundTruthMaterial: 24×24 jittered samples over each pixel's exact footprint).
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { openHarness, type HarnessPage } from './harness/page';
import { PATTERN_NAMES } from '../../src/reference/pattern/index';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

type Errors = Record<string, { magnified: number; minified: number }>;
// The benchmark's view (bench/aa.bench.ts) at two of its zoom levels.
const VIEW = { kind: 'grazing', height: 1, pitchDeg: 14, fov: 50 } as const;
const MODES = [
  { label: 'none', options: { antialias: 'none' } },
  { label: 'fwidth', options: { antialias: 'fwidth' } },
  { label: 'box', options: { antialias: 'box' } },
  { label: 'ss4', options: { antialias: 'supersample', samples: 4 } },
];
// Margin: each target must hold with 10% to spare.
const MARGIN = 0.9;

async function errors(pattern: string, frequency: number, range: [number, number]) {
  const out = await h.call<{ errors: Errors; counts: { magnified: number; minified: number } }>('patternErrors', {
    width: 320, height: 200, view: VIEW, truthSamples: 24, range, modes: MODES,
    material: { pattern, frequency, width: 0.4, color1: '#f2b233', color2: '#1f3a66' },
  });
  return out;
}

describe('error ordering against the ground truth', () => {
  for (const pattern of PATTERN_NAMES) {
    it(`${pattern}, magnified view (footprints 1/8 to 1 period): fwidth ≤ ½ none, box ≤ fwidth`, async () => {
      const { errors: e, counts } = await errors(pattern, 2600, [1 / 8, 1]); // ~8 px per period at the bottom row
      expect(counts.magnified).toBeGreaterThan(2000);
      expect(e.fwidth.magnified).toBeLessThanOrEqual(0.5 * MARGIN * e.none.magnified);
      expect(e.box.magnified).toBeLessThanOrEqual(e.fwidth.magnified);
    });
    it(`${pattern}, minified view (footprints 1 to 16 periods): box ≤ ¼ fwidth and ≤ 1.5 × supersample 4×4`, async () => {
      const { errors: e, counts } = await errors(pattern, 2600 * 8, [1, 16]);
      expect(counts.minified).toBeGreaterThan(2000);
      expect(e.box.minified).toBeLessThanOrEqual(0.25 * MARGIN * e.fwidth.minified);
      expect(e.box.minified).toBeLessThanOrEqual(1.5 * MARGIN * e.ss4.minified);
    });
  }
});
