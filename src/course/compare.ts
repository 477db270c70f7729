/** An RGBA8 picture, top row first. */
export interface Picture {
  width: number;
  height: number;
  data: Uint8Array;
}

/** How one picture differs from another, in /255 over the pixels either covers. */
export interface Difference {
  /** 99th percentile of the per-pixel error (the pass measure). */
  p99: number;
  max: number;
  mean: number;
  /** Mean of (a − b) over the channels: > 0 when `a` is brighter. */
  signedMean: number;
  /** Pixels covered by either picture (alpha > 0). */
  covered: number;
  /** Per pixel: the largest channel difference (alpha included), −1 where neither covers it. */
  errors: Int16Array;
}

/** The value at fraction q of the sorted values (nearest rank); 0 for none. */
export function percentile(values: ArrayLike<number>, q: number): number {
  if (values.length === 0) return 0;
  const sorted = Float64Array.from(values).sort();
  const rank = Math.min(sorted.length - 1, Math.max(0, Math.ceil(q * sorted.length) - 1));
  return sorted[rank];
}

/** Pixel against pixel. Both pictures must have one size. */
export function compare(a: Picture, b: Picture): Difference {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`pictures of different sizes: ${a.width}×${a.height} and ${b.width}×${b.height}`);
  const n = a.width * a.height;
  const errors = new Int16Array(n);
  const covered: number[] = [];
  let signed = 0;
  for (let i = 0; i < n; i++) {
    const o = 4 * i;
    if (a.data[o + 3] === 0 && b.data[o + 3] === 0) {
      errors[i] = -1;
      continue;
    }
    let e = Math.abs(a.data[o + 3] - b.data[o + 3]);
    for (let c = 0; c < 3; c++) {
      const d = a.data[o + c] - b.data[o + c];
      signed += d;
      e = Math.max(e, Math.abs(d));
    }
    errors[i] = e;
    covered.push(e);
  }
  const sum = covered.reduce((s, e) => s + e, 0);
  return {
    p99: percentile(covered, 0.99),
    max: covered.reduce((m, e) => Math.max(m, e), 0),
    mean: covered.length ? sum / covered.length : 0,
    signedMean: covered.length ? signed / (3 * covered.length) : 0,
    covered: covered.length,
    errors,
  };
}

/** How many distinct colours the covered pixels of a picture hold, up to `limit`. */
export function distinctColours(p: Picture, limit = 16): number {
  const seen = new Set<number>();
  for (let i = 0; i < p.width * p.height && seen.size < limit; i++) {
    const o = 4 * i;
    if (p.data[o + 3] === 0) continue;
    seen.add((p.data[o] << 16) | (p.data[o + 1] << 8) | p.data[o + 2]);
  }
  return seen.size;
}
