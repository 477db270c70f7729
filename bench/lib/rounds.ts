import { median } from './stats';

/** A ratio measured over interleaved rounds: the median of all frames, and each round's own ratio. */
export interface RoundRatio {
  median: number;
  rounds: number[];
  min: number;
  max: number;
}

/** ours / base from per-round frame times (rounds[r] = that round's frame times). */
export function roundRatio(ours: number[][], base: number[][]): RoundRatio {
  const rounds = ours.map((o, r) => median(o) / median(base[r]));
  return { median: median(ours.flat()) / median(base.flat()), rounds, min: Math.min(...rounds), max: Math.max(...rounds) };
}

/** "0.81× (0.78–0.86)": the median and the spread over rounds, and whether every round met the target. */
export function formatRatio(r: RoundRatio, target?: number): string {
  const text = `${r.median.toFixed(2)}× (${r.min.toFixed(2)}–${r.max.toFixed(2)})`;
  return target === undefined ? text : `${text} ${r.max <= target ? '✓' : '✗'}`;
}
