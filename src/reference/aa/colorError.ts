import type { Vec3 } from '../vec3';

/** Twin of src/glsl/aa/colorError.glsl: RMS over the channels of the difference of two linear colours. */
export function colorError(a: Vec3, b: Vec3): number {
  const d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return Math.sqrt((d0 * d0 + d1 * d1 + d2 * d2) / 3);
}

/**
 * RMSE in linear RGB over the pixels where mask is set, of two RGBA float images
 * (the benchmark's and the tests' error figure). Returns NaN for an empty mask.
 */
export function rmseLinear(a: ArrayLike<number>, b: ArrayLike<number>, mask: ArrayLike<number>): number {
  let sum = 0;
  let n = 0;
  for (let i = 0; i < mask.length; i++) {
    if (!mask[i]) continue;
    const o = i * 4;
    const d0 = a[o] - b[o], d1 = a[o + 1] - b[o + 1], d2 = a[o + 2] - b[o + 2];
    sum += (d0 * d0 + d1 * d1 + d2 * d2) / 3;
    n++;
  }
  return n ? Math.sqrt(sum / n) : NaN;
}
