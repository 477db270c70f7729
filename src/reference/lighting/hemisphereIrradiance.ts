import { dot, mix, type Vec3 } from '../vec3';

/** Twin of src/glsl/lighting/hemisphereIrradiance.glsl */
export const hemisphereIrradiance = (n: Vec3, up: Vec3, skyColor: Vec3, groundColor: Vec3): Vec3 =>
  mix(groundColor, skyColor, 0.5 * dot(n, up) + 0.5);
