import type { Pixels } from '../harness/page';
import type { Reference } from './reference';

export interface Comparison {
  /** Pixels compared (the reference's interior). */
  compared: number;
  /** Fraction of them within the tolerance on every channel. */
  withinFraction: number;
  /** Largest channel difference, /255. */
  worst: number;
  /** Spread of the reference's values over the compared pixels, /255 (a flat image proves little). */
  range: number;
}

/** GPU pixels against the reference, channel by channel, over the reference's mask. */
export function compare(gpu: Pixels, ref: Reference, tolerance: number): Comparison {
  let compared = 0;
  let within = 0;
  let worst = 0;
  let lo = 255;
  let hi = 0;
  for (let k = 0; k < ref.size * ref.size; k++) {
    if (!ref.mask[k]) continue;
    compared++;
    let d = 0;
    for (let ch = 0; ch < 3; ch++) {
      const r = ref.srgb8[k * 3 + ch];
      d = Math.max(d, Math.abs(gpu.data[k * 4 + ch] - r));
      lo = Math.min(lo, r);
      hi = Math.max(hi, r);
    }
    worst = Math.max(worst, d);
    if (d <= tolerance) within++;
  }
  return { compared, withinFraction: compared ? within / compared : 0, worst, range: hi - lo };
}

/** Largest and mean per-channel difference between two GPU images over a mask. */
export function diffImages(a: Pixels, b: Pixels, mask?: Uint8Array): { max: number; mean: number; fractionOver: (t: number) => number } {
  const diffs: number[] = [];
  for (let k = 0; k < a.width * a.height; k++) {
    if (mask && !mask[k]) continue;
    let d = 0;
    for (let ch = 0; ch < 3; ch++) d = Math.max(d, Math.abs(a.data[k * 4 + ch] - b.data[k * 4 + ch]));
    diffs.push(d);
  }
  const max = diffs.reduce((m, d) => Math.max(m, d), 0);
  const mean = diffs.reduce((s, d) => s + d, 0) / Math.max(1, diffs.length);
  return { max, mean, fractionOver: (t) => diffs.filter((d) => d > t).length / Math.max(1, diffs.length) };
}
