import { fract } from '../vec3';
import { pulseIntegral1 } from './pulseIntegral';

/** Twin of src/glsl/aa/pulseBoxRms.glsl. */
export function pulseBoxHalfWidth(x: number, h: number, w: number): number {
  const y = fract(x);
  return (pulseIntegral1(y + h, w) - pulseIntegral1(y - h, w)) / (2 * h);
}

export const pulseBoxRms = (x: number, dx: number, dy: number, w: number): number =>
  pulseBoxHalfWidth(x, Math.max(0.5 * Math.sqrt(dx * dx + dy * dy), 1e-4), w);
