// Light changes never make a frame wait for a compile (lightLoop 'auto', issue 16): the first
// frame after adding, hiding or recolouring a light draws the right picture (three's, for the
// same lights) with a program that is already compiled, and takes about as long as the frames
// right after it; the program made for the new lights compiles in the background afterwards.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { decodePixels, openHarness, type EncodedPixels, type HarnessPage } from './harness/page';
import { formatStats, pixelStats } from './lighting/pixelStats';

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness();
});
afterAll(async () => h?.close());

interface Step {
  name: string;
  firstMs: number;
  nextMs: number;
  compiled: number;
  drawnWith: string;
  ours: EncodedPixels;
  three: EncodedPixels;
}

describe('the first frame after a light change', () => {
  it('is correct, compiles nothing, and is not a stall (within 1.5× of the frames right after it)', async () => {
    const steps = await h.call<Step[]>('lightChangeFrames', { size: 256 });
    expect(steps).toHaveLength(4);
    for (const s of steps) {
      const stats = pixelStats(decodePixels(s.ours), decodePixels(s.three));
      console.log(`[light change] ${s.name}: first frame ${s.firstMs.toFixed(1)} ms, next ${s.nextMs.toFixed(1)} ms, drawn with "${s.drawnWith}"; ${formatStats(stats)}`);
      expect(s.compiled, s.name).toBe(0);
      expect(stats.coverage).toBeGreaterThan(0.3);
      expect(stats.max, `${s.name}: ${formatStats(stats)}`).toBeLessThanOrEqual(1);
      // + 50 ms for a busy machine's scheduling (two test files share two cores); a compile the
      // frame waited for costs 130–210 ms here on SwiftShader (measured: the first draw of a new program)
      expect(s.firstMs, s.name).toBeLessThanOrEqual(1.5 * s.nextMs + 50);
    }
  });
});
