import type { Vec3 } from '../vec3';

/** Twin of slColorError (src/glsl/aa/colorError.glsl): RMS over the channels of the difference of two linear colours. */
export function colorError(a: Vec3, b: Vec3): number {
  const d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return Math.sqrt((d0 * d0 + d1 * d1 + d2 * d2) / 3);
}
