// slSRGBTransferOETF — three's sRGBTransferOETF without pow(): the curve as a quartic in x^(1/4)
// (two square roots), within 0.011/255 of three's form; x·12.92 below 0.0031308.
// Twin: sRGBTransferOETF in src/reference/output.ts (GLSL sibling: src/glsl/lighting/sRGBTransferOETF.glsl)
import { Fn, lessThanEqual, max, mix, sqrt, vec3, vec4 } from 'three/tsl';
import type { Vec4 } from './types';
import { layout } from './layout';

export const slSRGBTransferOETF = Fn(([value]: [Vec4]) => {
  const u = sqrt(sqrt(max(value.rgb, 0.0))).toVar();
  const curve = u.mul(0.08129393).sub(0.33540458).mul(u).add(1.12259039).mul(u).add(0.19617101).mul(u).sub(0.06461618);
  return vec4(mix(curve, value.rgb.mul(12.92), vec3(lessThanEqual(value.rgb, vec3(0.0031308)))), value.a);
}).setLayout(layout('slSRGBTransferOETF', 'vec4', ['value', 'vec4']));
