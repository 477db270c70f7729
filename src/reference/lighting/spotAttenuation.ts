import { clamp } from '../vec3';

/** Twin of slSpotAttenuation (src/glsl/lighting/spotAttenuation.glsl): smoothstep with the division done beforehand. */
export function spotAttenuation(angleCos: number, scale: number, offset: number): number {
  const t = clamp(angleCos * scale + offset, 0, 1);
  return t * t * (3 - 2 * t);
}

/** Parameters that let every direction through: for lights that are not spots. */
export const NO_SPOT: readonly [number, number] = [0, 1];
