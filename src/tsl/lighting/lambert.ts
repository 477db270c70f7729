// slLambert — Lambertian diffuse reflectance max(n·l, 0): light from behind adds nothing.
// n: unit normal; l: unit vector to the light, in the same space.
// Twin: lambert in src/reference/lighting/lambert.ts (GLSL sibling: src/glsl/lighting/lambert.glsl)
import { Fn, dot, max } from 'three/tsl';
import type { Vec3 } from './types';
import { layout } from './layout';

export const slLambert = Fn(([n, l]: [Vec3, Vec3]) => max(dot(n, l), 0.0)).setLayout(layout('slLambert', 'float', ['n', 'vec3'], ['l', 'vec3']));
