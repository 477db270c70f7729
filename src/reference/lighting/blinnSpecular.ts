import { add, dot, scale, step, type Vec3 } from '../vec3';

/** Twin of slBlinnSpecular (src/glsl/lighting/blinnSpecular.glsl). */
export function blinnSpecular(n: Vec3, l: Vec3, e: Vec3, p: number): number {
  let h = add(l, e);
  h = scale(h, 1 / Math.sqrt(Math.max(dot(h, h), 1e-12)));
  const lit = 1 - step(dot(n, l), 0);
  return lit * Math.pow(Math.max(dot(n, h), 1e-8), p);
}
