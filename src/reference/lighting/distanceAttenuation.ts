import { clamp } from '../vec3';

/** Twin of slDistanceAttenuation (src/glsl/lighting/distanceAttenuation.glsl; three.js getDistanceAttenuation, given 1/cutoff). */
export function distanceAttenuation(d: number, invCutoff: number, decay: number): number {
  const falloff = 1 / Math.max(Math.pow(d, decay), 0.01);
  const r = (d * invCutoff) ** 2;
  const x = clamp(1 - r * r, 0, 1);
  return falloff * x * x;
}
