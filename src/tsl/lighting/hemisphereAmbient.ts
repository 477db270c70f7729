// slHemisphereAmbient — any number of HemisphereLights (and ambient lights) in one step: each is
// affine in n, so their sum is base + gradient·n (packLights folds them on the CPU).
// Twin: hemisphereAmbient in src/reference/lighting/hemisphereAmbient.ts (GLSL sibling: src/glsl/lighting/hemisphereAmbient.glsl)
import { Fn } from 'three/tsl';
import type { Mat3, Vec3 } from './types';
import { layout } from './layout';

export const slHemisphereAmbient = Fn(([n, base, gradient]: [Vec3, Vec3, Mat3]) => base.add(gradient.mul(n))).setLayout(
  layout('slHemisphereAmbient', 'vec3', ['n', 'vec3'], ['base', 'vec3'], ['gradient', 'mat3']),
);
