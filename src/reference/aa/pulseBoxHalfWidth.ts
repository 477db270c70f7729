import { fract } from '../vec3';
import { pulseIntegral1 } from './pulseIntegral';

/** Twin of slPulseBoxHalfWidth (src/glsl/aa/pulseBoxHalfWidth.glsl): the pulse train's average over [x - h, x + h]. */
export function pulseBoxHalfWidth(x: number, h: number, w: number): number {
  const y = fract(x);
  return (pulseIntegral1(y + h, w) - pulseIntegral1(y - h, w)) / (2 * h);
}
