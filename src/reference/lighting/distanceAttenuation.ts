import { clamp } from '../vec3';

/** Twin of src/glsl/lighting/distanceAttenuation.glsl (three.js getDistanceAttenuation). */
export function distanceAttenuation(d: number, cutoff: number, decay: number): number {
  const falloff = 1 / Math.max(Math.pow(d, decay), 0.01);
  const r = (d / Math.max(cutoff, 1e-20)) ** 2;
  const x = clamp(1 - r * r, 0, 1);
  return falloff * (cutoff > 0 ? x * x : 1);
}
