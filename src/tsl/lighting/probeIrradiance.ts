// slProbeIrradiance — the band-2 (quadratic) part of three.js's LightProbe irradiance at the unit
// normal n: Σ q_k·m_k(n) over the monomials x², y², z², xy, xz, yz. The constant and linear bands
// fold into the ambient colour and the hemisphere gradient on the CPU (probeFold.ts). The GLSL
// reads the six colours from a uniform the material declares; here they are arguments.
// Twin: probeIrradiance in src/reference/lighting/probeIrradiance.ts (GLSL sibling: src/glsl/lighting/probeIrradiance.glsl)
import { Fn } from 'three/tsl';
import { layout } from './layout';
import type { Vec3 } from './types';

export const slProbeIrradiance = Fn(([n, q0, q1, q2, q3, q4, q5]: [Vec3, Vec3, Vec3, Vec3, Vec3, Vec3, Vec3]) =>
  q0
    .mul(n.x.mul(n.x))
    .add(q1.mul(n.y.mul(n.y)))
    .add(q2.mul(n.z.mul(n.z)))
    .add(q3.mul(n.x.mul(n.y)))
    .add(q4.mul(n.x.mul(n.z)))
    .add(q5.mul(n.y.mul(n.z))),
).setLayout(layout('slProbeIrradiance', 'vec3', ['n', 'vec3'], ['q0', 'vec3'], ['q1', 'vec3'], ['q2', 'vec3'], ['q3', 'vec3'], ['q4', 'vec3'], ['q5', 'vec3']));
