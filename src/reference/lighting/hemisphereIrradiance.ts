import { dot, mix, type Vec3 } from '../vec3';

/**
 * three.js's HemisphereLight at unit normal n: ground colour below, sky above, mixed by
 * 0.5·(n·up) + 0.5 (colours include the intensity). No shader evaluates it: the runtime (src/materials/lighting/packLights.ts) folds
 * every hemisphere light into slHemisphereAmbient's base + gradient·n, and this is the spec
 * that folding is tested against (test/unit/lightingTwins.test.ts).
 */
export const hemisphereIrradiance = (n: Vec3, up: Vec3, skyColor: Vec3, groundColor: Vec3): Vec3 =>
  mix(groundColor, skyColor, 0.5 * dot(n, up) + 0.5);
