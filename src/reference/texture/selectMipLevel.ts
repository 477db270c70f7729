/**
 * How the hardware turns λ into levels (OpenGL ES 3.0 §3.8.10.4), given the last
 * level q of the chain:
 *   *_MIPMAP_NEAREST: the one level d = ⌈λ + ½⌉ − 1 (λ > ½), else 0, clamped to q;
 *   *_MIPMAP_LINEAR: the levels ⌊λ⌋ and ⌊λ⌋ + 1 blended by fract(λ), clamped to q.
 * λ ≤ 0 uses the magnification filter on level 0.
 */
export function nearestMipLevel(lambda: number, maxLevel: number): number {
  if (lambda <= 0.5) return 0;
  return Math.min(Math.ceil(lambda + 0.5) - 1, maxLevel);
}

export function linearMipLevels(lambda: number, maxLevel: number): { lower: number; upper: number; t: number } {
  const l = Math.min(Math.max(lambda, 0), maxLevel);
  const lower = Math.floor(l);
  const upper = Math.min(lower + 1, maxLevel);
  return { lower, upper, t: upper === lower ? 0 : l - lower };
}
