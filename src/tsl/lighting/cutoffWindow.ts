// slCutoffWindow — three.js's smooth window to zero at a light's cut-off distance,
// (1 − (d/cutoff)^4)² clamped, given r = d / cutoff (0: no cut-off, where it is exactly 1).
// (d/cutoff)^4 by multiplication: pow() of a negative base is undefined in WGSL and GLSL.
// Twin: cutoffWindow in src/reference/lighting/distanceAttenuation.ts (GLSL sibling: src/glsl/lighting/cutoffWindow.glsl)
import { Fn, clamp, float } from 'three/tsl';
import type { Float } from './types';
import { layout } from './layout';

export const slCutoffWindow = Fn(([r]: [Float]) => {
  const r2 = r.mul(r).toVar();
  const x = clamp(float(1.0).sub(r2.mul(r2)), 0.0, 1.0).toVar();
  return x.mul(x);
}).setLayout(layout('slCutoffWindow', 'float', ['r', 'float']));
