// slBlinnSpecular — Blinn-Phong highlight max(n·h, 0)^p, h = normalize(l + e); zero where n·l <= 0.
// h is normalised by hand so that l = -e gives 0, not NaN.
// Twin: blinnSpecular in src/reference/lighting/blinnSpecular.ts (GLSL sibling: src/glsl/lighting/blinnSpecular.glsl)
import { Fn, dot, float, inverseSqrt, max, pow, step } from 'three/tsl';
import type { Float, Vec3 } from './types';
import { layout } from './layout';

export const slBlinnSpecular = Fn(([n, l, e, p]: [Vec3, Vec3, Vec3, Float]) => {
  const sum = l.add(e);
  const h = sum.mul(inverseSqrt(max(dot(sum, sum), 1e-12)));
  const lit = float(1.0).sub(step(dot(n, l), 0.0));
  return lit.mul(pow(max(dot(n, h), 1e-8), p));
}).setLayout(layout('slBlinnSpecular', 'float', ['n', 'vec3'], ['l', 'vec3'], ['e', 'vec3'], ['p', 'float']));
