import { dot, type Vec3 } from '../vec3';

/** Twin of slLambert (src/glsl/lighting/lambert.glsl): max(n·l, 0). */
export const lambert = (n: Vec3, l: Vec3): number => Math.max(dot(n, l), 0);
