/** Twin of slPulseIntegral2 (src/glsl/aa/pulseIntegral2.glsl): the second antiderivative of the pulse train of duty w. */
export function pulseIntegral2(x: number, w: number): number {
  const n = Math.floor(x);
  const f = x - n;
  const m = Math.min(f, w);
  return w * n * (n - 1) * 0.5 + n * (w - 0.5 * w * w) + n * w * f + 0.5 * m * m + w * Math.max(f - w, 0);
}

/** Twin of slPulseIntegral1 (src/glsl/aa/pulseIntegral1.glsl): floor(x)·w + min(fract(x), w). */
export const pulseIntegral1 = (x: number, w: number): number => Math.floor(x) * w + Math.min(x - Math.floor(x), w);
