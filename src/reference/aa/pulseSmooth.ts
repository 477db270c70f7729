import { smoothstep } from '../vec3';
import { pulseCentre } from './pulse';

/** Twin of slPulseSmooth (src/glsl/aa/pulseSmooth.glsl): both edges of each period smoothed over [-e, e]. */
export function pulseSmooth(x: number, w: number, e: number): number {
  e = Math.max(e, 1e-6);
  const c = pulseCentre(x, w);
  const hw = 0.5 * w;
  const s = (t: number) => smoothstep(-e, e, t);
  return s(c + hw + 1) - s(c - hw + 1) + s(c + hw) - s(c - hw) + s(c + hw - 1) - s(c - hw - 1);
}
