import { clamp, fract, mixScalar, step } from '../vec3';
import { pulseCentre } from './pulse';
import { pulseIntegral2 } from './pulseIntegral';
import { trapezoidCdf } from './trapezoidCdf';

/** Twin of slPulseBox (src/glsl/aa/pulseBox.glsl): exact average of the pulse train over the linearised pixel footprint. */
export function pulseBox(x: number, dx: number, dy: number, w: number): number {
  const h = Math.max(0.5 * Math.max(Math.abs(dx), Math.abs(dy)), 1e-7);
  const k = Math.max(0.5 * Math.min(Math.abs(dx), Math.abs(dy)), 0.01 * h);
  const c = pulseCentre(x, w);
  const hw = 0.5 * w;
  const T = (d: number) => trapezoidCdf(d, h, k);
  const near = T(c + hw) - T(c - hw) + T(-(c - hw + 1)) + T(c + hw - 1);
  const y = fract(x);
  const P = (t: number) => pulseIntegral2(t, w);
  const far = (P(y + h + k) - P(y + h - k) - P(y - h + k) + P(y - h - k)) / (4 * h * k);
  return mixScalar(near, clamp(far, 0, 1), step(0.5, h + k));
}
