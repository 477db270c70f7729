// An oracle for baked patterns that shares nothing with the library: each pattern as the
// lecture and DESIGN.md define it, point-sampled (1 = color1), written out here, and its
// average over a texel's square of uv by brute-force supersampling.
//
// The samples are a Fibonacci lattice (N points, x = (i + ½)/N, y = (i·F′ mod N + ½)/N,
// F′ the Fibonacci number before N): its N x's and N y's are all distinct, so an
// axis-aligned edge (stripes, checker, grid) is counted to within 1/N of the texel, and a
// curved one (dots, rings) to about the lattice's discrepancy — far tighter than an
// S×S grid of the same cost (1/S per edge).

export type PatternKind = 'stripes' | 'checker' | 'grid' | 'dots' | 'rings';

const fract = (x: number): number => x - Math.floor(x);

/** The point-sampled pattern at (u, v), frequency f, width w: 1 where it shows color1. */
export const POINT_PATTERNS: Record<PatternKind, (u: number, v: number, f: number, w: number) => number> = {
  // The lecture's stripes: su = fract(u·f), color1 where su < width.
  stripes: (u, _v, f, w) => (fract(u * f) < w ? 1 : 0),
  // color1 where floor(u·f) + floor(v·f) is even.
  checker: (u, v, f) => ((Math.floor(u * f) + Math.floor(v * f)) % 2 === 0 ? 1 : 0),
  // Lines of width w (in cells) centred on the cell borders, in u and in v.
  grid: (u, v, f, w) => (fract(u * f + w / 2) < w || fract(v * f + w / 2) < w ? 1 : 0),
  // A disc of diameter w (in cells) at the centre of each cell.
  dots: (u, v, f, w) => (Math.hypot(fract(u * f) - 0.5, fract(v * f) - 0.5) < w / 2 ? 1 : 0),
  // Rings around the centre of uv: fract(f·|uv − ½|) < w.
  rings: (u, v, f, w) => (fract(f * Math.hypot(u - 0.5, v - 0.5)) < w ? 1 : 0),
};

/** The Fibonacci numbers (F, F′) with F ≥ n: the lattice size and its generator. */
function fibonacciLattice(n: number): [number, number] {
  let [a, b] = [1, 2];
  while (b < n) [a, b] = [b, a + b];
  return [b, a];
}

/**
 * The coverage of color1 averaged over the square [u0, u0 + s] × [v0, v0 + s], from at
 * least `samples` point samples.
 */
export function supersampledCoverage(kind: PatternKind, f: number, w: number, u0: number, v0: number, s: number, samples: number): number {
  const [N, g] = fibonacciLattice(samples);
  const point = POINT_PATTERNS[kind];
  let sum = 0;
  for (let i = 0; i < N; i++) sum += point(u0 + ((i + 0.5) / N) * s, v0 + ((((i * g) % N) + 0.5) / N) * s, f, w);
  return sum / N;
}
