// slDistanceAttenuation — three.js's falloff for point and spot lights: 1 / max(d^decay, 0.01),
// windowed smoothly to zero at the cut-off. invCutoff is 1/cut-off (0: none), so the window needs
// no division and no branch; (d/cutoff)^4 by multiplication.
// Twin: distanceAttenuation in src/reference/lighting/distanceAttenuation.ts (GLSL sibling: src/glsl/lighting/distanceAttenuation.glsl)
import { Fn, clamp, float, max, pow } from 'three/tsl';
import type { Float } from './types';
import { layout } from './layout';

export const slDistanceAttenuation = Fn(([d, invCutoff, decay]: [Float, Float, Float]) => {
  const falloff = float(1.0).div(max(pow(d, decay), 0.01));
  const r = d.mul(invCutoff).toVar();
  r.assign(r.mul(r));
  const x = clamp(float(1.0).sub(r.mul(r)), 0.0, 1.0);
  return falloff.mul(x).mul(x);
}).setLayout(layout('slDistanceAttenuation', 'float', ['d', 'float'], ['invCutoff', 'float'], ['decay', 'float']));
