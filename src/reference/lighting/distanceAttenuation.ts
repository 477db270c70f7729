import { clamp } from '../vec3';

/** Twin of slCutoffWindow (src/glsl/lighting/cutoffWindow.glsl): three's window, given r = d / cutoff (0: none). */
export function cutoffWindow(r: number): number {
  const x = clamp(1 - r ** 4, 0, 1);
  return x * x;
}

/** Twin of slDistanceAttenuation (src/glsl/lighting/distanceAttenuation.glsl; three.js getDistanceAttenuation, given 1/cutoff). */
export function distanceAttenuation(d: number, invCutoff: number, decay: number): number {
  return cutoffWindow(d * invCutoff) / Math.max(Math.pow(d, decay), 0.01);
}
