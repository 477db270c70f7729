// The Procedural page's own arithmetic: the error statistics it prints and the blur it converts from pixels.
import { describe, expect, it } from 'vitest';
import { blurFromPixels } from '../../src/lab/pages/procedural/blurPixels';
import { errorStats, formatStats } from '../../src/lab/pages/procedural/errorStats';

/** RGBA floats: R the error, G 1 on the probe. */
const image = (pixels: [number, boolean][]) => Float32Array.from(pixels.flatMap(([e, on]) => [e, on ? 1 : 0, 0, 1]));

describe('errorStats', () => {
  it('counts only the probe pixels: mean and nearest-rank p99', () => {
    // 200 probe pixels with errors 0.001·k, k = 1..200, and 50 off the probe with huge errors.
    const pixels: [number, boolean][] = [];
    for (let k = 1; k <= 200; k++) pixels.push([0.001 * k, true]);
    for (let k = 0; k < 50; k++) pixels.push([9, false]);
    const s = errorStats(image(pixels));
    expect(s.pixels).toBe(200);
    expect(s.mean).toBeCloseTo(0.1005, 6); // (1 + … + 200)/200 · 0.001
    expect(s.p99).toBeCloseTo(0.198, 6); // the 198th of 200: 99 % of the pixels are at most it
  });

  it('a single pixel is its own mean and p99; no probe pixels is said so', () => {
    expect(errorStats(image([[0.25, true]]))).toMatchObject({ mean: 0.25, p99: 0.25, pixels: 1 });
    const none = errorStats(image([[0.5, false]]));
    expect(none.pixels).toBe(0);
    expect(formatStats(none)).toBe('no probe pixels');
    expect(formatStats({ mean: 0.01234, p99: 0.5, pixels: 3 })).toBe('mean 0.0123 · p99 0.5000');
  });
});

describe('blurFromPixels', () => {
  it("1 pixel is the 'fwidth' mode's half-width, fwidth/2; W pixels W times that", () => {
    // A pixel spanning 0.04 periods: fwidth's edge is smoothstep over ±0.02 periods.
    expect(blurFromPixels(1, 0.04)).toBeCloseTo(0.02, 12);
    expect(blurFromPixels(10, 0.04)).toBeCloseTo(0.2, 12);
    expect(blurFromPixels(0, 0.04)).toBe(0);
  });

  it('is capped at half a period, the widest edge a period holds', () => {
    expect(blurFromPixels(100, 0.04)).toBe(0.5);
  });
});
