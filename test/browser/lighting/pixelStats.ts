import { expect } from 'vitest';
import { decodePixels, type EncodedPixels, type Pixels } from '../harness/page';

/**
 * Two renders of one scene compared pixel by pixel: each pixel's difference is the largest
 * of its three colour channels' absolute differences, in /255 units (alpha is not compared:
 * the canvas is opaque).
 */
export interface PixelStats {
  /** Pixels the statistics are over (see `covered`). */
  compared: number;
  /** Fraction of the image compared: pixels where either render is not the clear colour. */
  coverage: number;
  /** 99th percentile of the per-pixel difference, /255. */
  p99: number;
  /** 99.9th percentile of the per-pixel difference, /255: the worst pixel but for one in a thousand. */
  p999: number;
  /** Fraction of compared pixels whose difference is over 24/255. */
  over24: number;
  /** Largest per-pixel difference, /255. */
  max: number;
  /** Mean per-pixel difference, /255. */
  mean: number;
  /** Fraction of compared pixels whose difference is over `t`/255. */
  fractionOver: (t: number) => number;
}

/** Per-pixel max-channel absolute difference, /255, over every pixel (Uint8Array: 0…255). */
export function pixelDiffs(a: Pixels, b: Pixels): Uint8Array {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`images differ in size: ${a.width}×${a.height} and ${b.width}×${b.height}`);
  const n = a.width * a.height;
  const d = new Uint8Array(n);
  for (let k = 0; k < n; k++) {
    let m = 0;
    for (let ch = 0; ch < 3; ch++) m = Math.max(m, Math.abs(a.data[k * 4 + ch] - b.data[k * 4 + ch]));
    d[k] = m;
  }
  return d;
}

/**
 * Statistics of the per-pixel difference. By default over the pixels where either image is
 * not `clear` (the renderer's clear colour, black): pixels that both renders leave empty
 * are equal and would only dilute the percentile and the fraction. `all: true` compares
 * every pixel.
 */
export function pixelStats(a: Pixels, b: Pixels, options: { clear?: [number, number, number]; all?: boolean } = {}): PixelStats {
  const clear = options.clear ?? [0, 0, 0];
  const d = pixelDiffs(a, b);
  const isClear = (p: Pixels, k: number) => p.data[k * 4] === clear[0] && p.data[k * 4 + 1] === clear[1] && p.data[k * 4 + 2] === clear[2];
  const histogram = new Array<number>(256).fill(0);
  let compared = 0;
  let sum = 0;
  for (let k = 0; k < d.length; k++) {
    if (!options.all && isClear(a, k) && isClear(b, k)) continue;
    histogram[d[k]]++;
    compared++;
    sum += d[k];
  }
  const over = (t: number) => {
    let c = 0;
    for (let v = Math.floor(t) + 1; v < 256; v++) c += histogram[v];
    return compared ? c / compared : 0;
  };
  let max = 0;
  for (let v = 255; v >= 0; v--) {
    if (histogram[v]) {
      max = v;
      break;
    }
  }
  // Smallest value v with at least that fraction of the compared pixels at or below it.
  const percentile = (fraction: number): number => {
    let acc = 0;
    for (let v = 0; v < 256; v++) {
      acc += histogram[v];
      if (acc >= fraction * compared) return v;
    }
    return 255;
  };
  return { compared, coverage: compared / d.length, p99: percentile(0.99), p999: percentile(0.999), over24: over(24), max, mean: compared ? sum / compared : 0, fractionOver: over };
}

/** One line for a report: p99, the fraction over 24/255, the max and how much was compared. */
export function formatStats(s: PixelStats): string {
  return `p99 ${s.p99}/255, p99.9 ${s.p999}/255, >24/255 ${(s.over24 * 100).toFixed(3)}%, max ${s.max}/255, mean ${s.mean.toFixed(3)}, compared ${s.compared} px (${(s.coverage * 100).toFixed(1)}%)`;
}

// ---- the citizenship tests' expectation (test/browser/citizenship*.test.ts)

// Per pixel, the largest channel difference (/255). Over the pixels either render drew:
// the 99th percentile at most 3/255, at most 0.1% of them over 24/255; where the picture has
// no hard edge that may fall a pixel either way (shadow edges, clip lines, alpha cut-outs,
// hashes, lines), also the max at most 32/255.
export const P99 = 3;
export const OVER24 = 0.001;
export const TIGHT_MAX = 32;
// And always the worst pixel but one in a thousand (p99.9), so no case leaves its worst
// pixels unbounded: measured ≤ 1/255 in every citizenship, Gouraud and recipe case.
export const P999 = 2;

export interface Pair {
  three: EncodedPixels;
  ours: EncodedPixels;
  control?: EncodedPixels;
}

export interface Expectation {
  /** Bound on the max (/255), where it is naturally tight. */
  max?: number;
  /** Bound on the 99.9th percentile (/255); P999 unless given. */
  p999?: number;
  /**
   * The feature changes three's own picture: against three's scene without it, more than
   * `fraction` of the pixels differ by more than `over`/255 (else the case would prove nothing).
   */
  effect?: { over: number; fraction: number };
  /** The pictures must cover at least this fraction of the frame (default 0.2). */
  coverage?: number;
}

export function expectSamePixels(label: string, pair: Pair, e: Expectation = {}): PixelStats {
  const three = decodePixels(pair.three);
  const ours = decodePixels(pair.ours);
  const s = pixelStats(three, ours);
  let effectNote = '';
  let effect: PixelStats | null = null;
  if (e.effect && pair.control) {
    effect = pixelStats(three, decodePixels(pair.control));
    effectNote = `; three with/without the feature: ${(effect.fractionOver(e.effect.over) * 100).toFixed(2)}% of pixels over ${e.effect.over}/255`;
  }
  console.log(`[citizenship] ${label}: ${formatStats(s)}${effectNote}`);
  expect(s.coverage, `${label}: the scene covers enough of the frame`).toBeGreaterThanOrEqual(e.coverage ?? 0.2);
  if (effect && e.effect) expect(effect.fractionOver(e.effect.over), `${label}: the feature changes three's picture`).toBeGreaterThan(e.effect.fraction);
  expect(s.p99, `${label}: p99 ≤ ${P99}/255 (${formatStats(s)})`).toBeLessThanOrEqual(P99);
  expect(s.over24, `${label}: ≤ ${OVER24 * 100}% of pixels over 24/255 (${formatStats(s)})`).toBeLessThanOrEqual(OVER24);
  expect(s.p999, `${label}: p99.9 ≤ ${e.p999 ?? P999}/255 (${formatStats(s)})`).toBeLessThanOrEqual(e.p999 ?? P999);
  if (e.max !== undefined) expect(s.max, `${label}: max ≤ ${e.max}/255 (${formatStats(s)})`).toBeLessThanOrEqual(e.max);
  return s;
}

