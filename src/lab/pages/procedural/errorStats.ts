/** The error over a part of the view: its mean and 99th percentile over the probe's pixels. */
export interface ErrorStats {
  mean: number;
  p99: number;
  /** Pixels on the probe that were counted. */
  pixels: number;
}

/**
 * Statistics of an error image read back as RGBA floats: R the pixel's error, G 1 on the
 * probe and 0 off it (only the probe's pixels count). p99 is the nearest-rank percentile:
 * the smallest error that at least 99 % of the pixels do not exceed.
 */
export function errorStats(rgba: Float32Array): ErrorStats {
  const values: number[] = [];
  for (let i = 0; i < rgba.length; i += 4) if (rgba[i + 1] > 0.5) values.push(rgba[i]);
  if (values.length === 0) return { mean: NaN, p99: NaN, pixels: 0 };
  const sorted = Float64Array.from(values).sort();
  let sum = 0;
  for (const v of sorted) sum += v;
  return { mean: sum / sorted.length, p99: sorted[Math.ceil(0.99 * sorted.length) - 1], pixels: sorted.length };
}

/** "mean 0.012 · p99 0.087" (errors in linear RGB, 0..1). */
export function formatStats(s: ErrorStats): string {
  return s.pixels === 0 ? 'no probe pixels' : `mean ${s.mean.toFixed(4)} · p99 ${s.p99.toFixed(4)}`;
}
