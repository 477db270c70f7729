import { dot, reflect, scale, step, type Vec3 } from '../vec3';

/** Twin of slPhongSpecular (src/glsl/lighting/phongSpecular.glsl). */
export function phongSpecular(n: Vec3, l: Vec3, e: Vec3, p: number): number {
  const r = reflect(scale(l, -1), n);
  const lit = 1 - step(dot(n, l), 0);
  return lit * Math.pow(Math.max(dot(e, r), 1e-8), p);
}
