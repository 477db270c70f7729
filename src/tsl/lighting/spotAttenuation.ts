// slSpotAttenuation — three.js's spot cone smoothstep(coneCos, penumbraCos, angleCos) with the
// division done once per light on the CPU: scale = 1/(penumbraCos − coneCos), offset = −coneCos·scale.
// scale 0, offset 1 gives 1 everywhere (a light with no cone).
// Twin: spotAttenuation in src/reference/lighting/spotAttenuation.ts (GLSL sibling: src/glsl/lighting/spotAttenuation.glsl)
import { Fn, clamp, float } from 'three/tsl';
import type { Float } from './types';
import { layout } from './layout';

export const slSpotAttenuation = Fn(([angleCos, scale, offset]: [Float, Float, Float]) => {
  const t = clamp(angleCos.mul(scale).add(offset), 0.0, 1.0);
  return t.mul(t).mul(float(3.0).sub(t.mul(2.0)));
}).setLayout(layout('slSpotAttenuation', 'float', ['angleCos', 'float'], ['scale', 'float'], ['offset', 'float']));
