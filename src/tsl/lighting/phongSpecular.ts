// slPhongSpecular — Phong's highlight max(e·r, 0)^p with r = reflect(-l, n); zero where n·l <= 0.
// The base is kept above zero, so that 0^0 is 1 as in the GLSL.
// Twin: phongSpecular in src/reference/lighting/phongSpecular.ts (GLSL sibling: src/glsl/lighting/phongSpecular.glsl)
import { Fn, dot, float, max, pow, reflect, step } from 'three/tsl';
import type { Float, Vec3 } from './types';
import { layout } from './layout';

export const slPhongSpecular = Fn(([n, l, e, p]: [Vec3, Vec3, Vec3, Float]) => {
  const r = reflect(l.negate(), n);
  const lit = float(1.0).sub(step(dot(n, l), 0.0));
  return lit.mul(pow(max(dot(e, r), 1e-8), p));
}).setLayout(layout('slPhongSpecular', 'float', ['n', 'vec3'], ['l', 'vec3'], ['e', 'vec3'], ['p', 'float']));
