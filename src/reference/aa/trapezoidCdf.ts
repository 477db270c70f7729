import { sign } from './vec2';

/** Twin of slTrapezoidCdf (src/glsl/aa/trapezoidCdf.glsl): P(U(-h,h) + U(-k,k) < d), h >= k. */
export function trapezoidCdf(d: number, h: number, k: number): number {
  h = Math.max(h, 1e-7);
  const s = Math.abs(d);
  const e = Math.max(k / (2 * h), 1e-6);
  const z = (s - h) / (2 * h);
  const q = Math.max(e - Math.abs(z), 0);
  return 0.5 + sign(d) * (Math.min(s / (2 * h), 0.5) - (q * q) / (4 * e));
}
