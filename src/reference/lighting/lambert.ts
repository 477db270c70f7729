import { dot, type Vec3 } from '../vec3';

/** Twin of src/glsl/lighting/lambert.glsl */
export const lambert = (n: Vec3, l: Vec3): number => Math.max(dot(n, l), 0);
export const lambertTwoSided = (n: Vec3, l: Vec3): number => Math.abs(dot(n, l));
