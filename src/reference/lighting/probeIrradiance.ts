import { add, scale, type Vec3 } from '../vec3';

/**
 * Twin of slProbeIrradiance (src/glsl/lighting/probeIrradiance.glsl): the irradiance of
 * three.js's LightProbes, their nine spherical-harmonic coefficients summed into `sh`, at the
 * unit world normal n (the GLSL brings a view-space normal to world space first). The maths is
 * three's shGetIrradianceAt (lights_pars_begin), term by term.
 */
export function probeIrradiance(n: Vec3, sh: readonly Vec3[]): Vec3 {
  const [x, y, z] = n;
  const weights = [0.886227, 2 * 0.511664 * y, 2 * 0.511664 * z, 2 * 0.511664 * x, 2 * 0.429043 * x * y, 2 * 0.429043 * y * z, 0.743125 * z * z - 0.247708, 2 * 0.429043 * x * z, 0.429043 * (x * x - y * y)];
  return weights.reduce<Vec3>((sum, w, i) => add(sum, scale(sh[i], w)), [0, 0, 0]);
}
