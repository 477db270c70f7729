// slDistanceAttenuation — three.js's falloff for point and spot lights: 1 / max(d^decay, 0.01),
// windowed smoothly to zero at the cut-off (slCutoffWindow). invCutoff is 1/cut-off (0: none),
// so the window needs no division and no branch.
// Twin: distanceAttenuation in src/reference/lighting/distanceAttenuation.ts (GLSL sibling: src/glsl/lighting/distanceAttenuation.glsl)
import { Fn, max, pow } from 'three/tsl';
import type { Float } from './types';
import { layout } from './layout';
import { slCutoffWindow } from './cutoffWindow';

export const slDistanceAttenuation = Fn(([d, invCutoff, decay]: [Float, Float, Float]) =>
  slCutoffWindow(d.mul(invCutoff)).div(max(pow(d, decay), 0.01)),
).setLayout(layout('slDistanceAttenuation', 'float', ['d', 'float'], ['invCutoff', 'float'], ['decay', 'float']));
