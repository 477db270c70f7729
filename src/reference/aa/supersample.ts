import type { Vec2 } from './vec2';

/** Twin of slSupersampleOffset (src/glsl/aa/supersampleOffset.glsl): offset of sample (i, j) of n×n in the footprint spanned by dx, dy. */
export function supersampleOffset(dx: Vec2, dy: Vec2, i: number, j: number, n: number): Vec2 {
  const sx = (i + 0.5) / n - 0.5;
  const sy = (j + 0.5) / n - 0.5;
  return [dx[0] * sx + dy[0] * sy, dx[1] * sx + dy[1] * sy];
}
