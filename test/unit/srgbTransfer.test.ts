// slSRGBTransferOETF's twin (src/reference/output.ts) against three's sRGBTransferOETF form
// (linearToSRGB): the quartic stays within 0.011/255 of it on [0, 1], and flips an 8-bit
// value (by 1/255) on under 1% of a dense ramp.
import { describe, expect, it } from 'vitest';
import { linearToSRGB, sRGBTransferOETF } from '../../src/reference/output';

describe('sRGBTransferOETF (the lit materials’ sRGB output)', () => {
  it('is within 0.011/255 of three’s form over [0, 1], and changes under 1% of 8-bit values, each by 1', () => {
    const N = 200_000;
    let worst = 0;
    let flips = 0;
    for (let i = 0; i <= N; i++) {
      const x = i / N;
      const a = sRGBTransferOETF(x);
      const b = linearToSRGB(x);
      worst = Math.max(worst, Math.abs(a - b) * 255);
      const d = Math.abs(Math.round(Math.min(1, a) * 255) - Math.round(Math.min(1, b) * 255));
      expect(d).toBeLessThanOrEqual(1);
      if (d) flips++;
    }
    console.log(`FIGURE sRGBTransferOETF: worst ${worst.toFixed(4)}/255 from three's form; 8-bit changes on ${((100 * flips) / N).toFixed(2)}% of a ramp`);
    expect(worst).toBeLessThanOrEqual(0.011);
    expect(flips / N).toBeLessThan(0.01);
  });
  it('is three’s linear segment below 0.0031308, exactly', () => {
    for (const x of [0, 1e-4, 0.001, 0.0031308]) expect(sRGBTransferOETF(x)).toBe(x * 12.92);
  });
});
