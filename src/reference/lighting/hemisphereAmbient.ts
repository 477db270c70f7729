import { add, type Vec3 } from '../vec3';

/** Column-major 3×3 matrix, as GLSL's mat3. */
export type Mat3 = readonly number[];

/** Twin of slHemisphereAmbient (src/glsl/lighting/hemisphereAmbient.glsl): base + gradient·n. */
export function hemisphereAmbient(n: Vec3, base: Vec3, gradient: Mat3): Vec3 {
  const g = gradient;
  return add(base, [g[0] * n[0] + g[3] * n[1] + g[6] * n[2], g[1] * n[0] + g[4] * n[1] + g[7] * n[2], g[2] * n[0] + g[5] * n[1] + g[8] * n[2]]);
}
