import { Color, ColorManagement, Vector3 } from 'three';

/**
 * How much of an environment MeshStandardMaterial reflects, as one number for
 * MeshPhongMaterial's `reflectivity` (with AddOperation: the lit colour + environment ×
 * reflectivity).
 *
 * three's standard shader reflects the environment through the split-sum DFG term, F0·A + B
 * (A and B depend on roughness and n·v: its DFG table), plus its multiple-scattering energy
 * (computeMultiscattering, lights_physical_pars_fragment.glsl.js). A and B below are those
 * integrals for three's GGX (Smith-correlated visibility, Schlick Fresnel), averaged over
 * n·v as a sphere shows it to a camera (weight 2·n·v); the unit test integrates them again.
 * So a white metal reflects all of it at every roughness, a smooth plastic about 0.09 of it
 * (Fresnel at grazing angles), a rough one less (roughness dims that rim).
 *
 * What Phong cannot carry: the blur (its environment is sampled sharp, whatever the
 * roughness: the mean is right, not the shape), the tint (reflectivity is one number, so a
 * gold metal reflects the environment white: the number is the luminance of the coloured
 * reflectance), and the Fresnel rim (one value for every angle).
 */
export function environmentReflectance(roughness: number, reflectance: Color): number {
  const [a, b] = dfgMean(roughness);
  const k = ColorManagement.getLuminanceCoefficients(new Vector3());
  return withMultipleScattering(reflectance.r, a, b) * k.x + withMultipleScattering(reflectance.g, a, b) * k.y + withMultipleScattering(reflectance.b, a, b) * k.z;
}

/**
 * Sphere-mean (A, B) at roughness 0, 0.1, …, 1 (roughness at least 0.045, as three's
 * shader has it). Roughness 0 is the mirror: B = ∫ 2μ(1 − μ)⁵ dμ = 1/21, A = 20/21.
 */
const DFG_MEAN: readonly (readonly [number, number])[] = [
  [0.9524, 0.0476], [0.9524, 0.0471], [0.951, 0.0431], [0.9412, 0.0354], [0.9141, 0.0265], [0.8638, 0.0187],
  [0.7903, 0.0127], [0.6989, 0.0086], [0.5984, 0.0058], [0.4984, 0.004], [0.4064, 0.0028],
];

/** The table, linearly interpolated; roughness clamped to [0, 1]. */
export function dfgMean(roughness: number): [number, number] {
  const x = Math.min(Math.max(roughness, 0), 1) * (DFG_MEAN.length - 1);
  const i = Math.min(Math.floor(x), DFG_MEAN.length - 2);
  const t = x - i;
  const [a0, b0] = DFG_MEAN[i];
  const [a1, b1] = DFG_MEAN[i + 1];
  return [a0 + (a1 - a0) * t, b0 + (b1 - b0) * t];
}

/** Single scattering F0·A + B, plus three's multiple-scattering term for it (Fdez-Agüera 2019). */
function withMultipleScattering(f0: number, a: number, b: number): number {
  const single = f0 * a + b;
  const ess = a + b;
  const favg = f0 + (1 - f0) / 21;
  const multiple = ((single * favg) / (1 - (1 - ess) * favg)) * (1 - ess);
  return single + multiple;
}
