import { add, scale, type Vec3 } from '../vec3';

/**
 * Twin of slProbeIrradiance (src/glsl/lighting/probeIrradiance.glsl): the band-2 part of the
 * probes' irradiance at the unit normal n of the lighting space, from the colours `q` of the
 * monomials x², y², z², xy, xz, yz (the constant and linear bands go into the ambient colour and
 * the hemisphere gradient; src/materials/lighting/probeFold.ts folds three's coefficients).
 */
export function probeIrradiance(n: Vec3, q: readonly Vec3[]): Vec3 {
  const [x, y, z] = n;
  const monomials = [x * x, y * y, z * z, x * y, x * z, y * z];
  return monomials.reduce<Vec3>((sum, m, k) => add(sum, scale(q[k], m)), [0, 0, 0]);
}
