import { Color } from 'three';

/**
 * From the metallic-roughness model of MeshStandardMaterial (and glTF) to the classic
 * model's shininess, specular and diffuse colours: the lecture's "alternative workflow"
 * (metal keeps its colour in the highlight, plastic's is white; roughness sets the size and
 * the amount of the highlight), with three's own numbers.
 *
 * Size: shininess from roughness. A normalised Blinn-Phong lobe of exponent s has the peak
 * height and the curvature at the peak of a Beckmann distribution of width α when
 * s = 2/α² − 2 (Walter et al., "Microfacet Models for Refraction through Rough Surfaces",
 * EGSR 2007). GGX, which three uses, has the same peak with a narrower core and longer
 * tails; the energy factor below makes up the total. three's roughness is perceptual: its
 * shaders square it, α = roughness² (Burley 2012), so that is what goes in. Clamped to [1, 1000]:
 * below 1 the lobe is no longer a highlight (and pow(0, 0) is undefined in GLSL), above
 * 1000 it is smaller than a pixel; roughness 0 gives the maximum.
 *
 * Amount: three's MeshPhongMaterial normalises its lobe ((s/2 + 1)/π · (n·h)^s, with a
 * constant geometry term ¼), so a wider highlight is already a dimmer one. But that lobe,
 * white, sends back only (s + 2)/(2(s + 4)) of the light falling on it (averaged over the
 * directions of light and view, each cosine-weighted: a quarter for s = 0, a half for a
 * sharp lobe; the unit test integrates it), while three's GGX lobe with its
 * multiple-scattering compensation sends back all of it: a white metal under a light is
 * 2 to 3.3 times brighter than the same reflectance in Phong, more the rougher it is. So
 * the specular colour is the reflectance times highlightEnergy(s) = 2(s + 4)/(s + 2).
 *
 * Colour: three's own split (lights_physical_fragment.glsl.js): the reflectance (F0) is
 * mix(F0_dielectric, color, metalness) and the diffuse colour is color × (1 − metalness).
 * A metal has a coloured highlight and no diffuse; a plastic a white (0.04 grey) one over
 * its colour. The energy factor is the white metal's, used for every reflectance: a
 * dielectric's own ratio differs (its Fresnel rises at grazing angles, where the two lobes
 * differ most), between about 0.6 and 1.6 times the metal's, on a highlight that is a few
 * per cent of its light.
 *
 * Worked values (roughness → shininess → energy): 0 → 1000 → 2.0, 0.5 → 30 → 2.125,
 * √½ → 6 → 2.5, ≥ 0.904 → 1 → 3.33.
 */

/** F0 of a dielectric of index of refraction 1.5, the one three and glTF assume: ((1.5 − 1)/(1.5 + 1))². */
export const DIELECTRIC_F0 = 0.04;
/** The smallest shininess returned: a lobe wider than this is no longer a highlight. */
export const MIN_SHININESS = 1;
/** The largest shininess returned (roughness 0): a sharper lobe is below a pixel anyway. */
export const MAX_SHININESS = 1000;

/** The classic model's values for one metallic-roughness surface. */
export interface PhongEquivalent {
  shininess: number;
  /** The specular colour for MeshPhongMaterial: reflectance × highlightEnergy(shininess). */
  specular: Color;
  diffuse: Color;
  /** F0 itself, mix(f0, color, metalness), before the energy factor. */
  reflectance: Color;
}

const clamp01 = (x: number) => Math.min(Math.max(x, 0), 1);

/**
 * Blinn-Phong exponent equivalent to three's perceptual roughness: α = roughness²,
 * shininess = 2/α² − 2, clamped to [MIN_SHININESS, MAX_SHININESS]. Roughness is clamped
 * to [0, 1] first; it never increases when roughness does.
 */
export function shininessFromRoughness(roughness: number): number {
  const alpha = clamp01(roughness) ** 2;
  if (alpha === 0) return MAX_SHININESS;
  const shininess = 2 / (alpha * alpha) - 2;
  return Math.min(Math.max(shininess, MIN_SHININESS), MAX_SHININESS);
}

/**
 * How much brighter three's compensated GGX lobe is than its normalised Blinn-Phong lobe
 * of exponent `shininess`, for the same reflectance: 2(s + 4)/(s + 2), the inverse of the
 * Blinn-Phong lobe's mean albedo (see the top of this file). 4 at s = 0, 2 as s → ∞.
 */
export function highlightEnergy(shininess: number): number {
  const s = Math.max(shininess, 0);
  return (2 * (s + 4)) / (s + 2);
}

/**
 * F0 of MeshPhysicalMaterial's dielectric layer, as its shader computes it:
 * min(((ior − 1)/(ior + 1))² · specularColor, 1) · specularIntensity. ior 1.5, white,
 * intensity 1 gives DIELECTRIC_F0 grey. A new Color.
 */
export function dielectricF0(ior: number, specularColor: Color, specularIntensity: number): Color {
  const f = ((ior - 1) / (ior + 1)) ** 2;
  const c = specularColor.clone().multiplyScalar(f);
  return new Color(Math.min(c.r, 1), Math.min(c.g, 1), Math.min(c.b, 1)).multiplyScalar(specularIntensity);
}

/**
 * Reflectance (F0): mix(f0, color, metalness) (metalness clamped to [0, 1]). A metal's
 * has its colour; a dielectric's is f0 (0.04 grey by default). A new Color.
 */
export function specularFromMetalness(color: Color, metalness: number, f0: Color = new Color(DIELECTRIC_F0, DIELECTRIC_F0, DIELECTRIC_F0)): Color {
  return f0.clone().lerp(color, clamp01(metalness));
}

/** Diffuse colour: color × (1 − metalness) (metalness clamped to [0, 1]): metals have none. A new Color. */
export function diffuseFromMetalness(color: Color, metalness: number): Color {
  return color.clone().multiplyScalar(1 - clamp01(metalness));
}

/**
 * The whole mapping: (roughness, metalness, color[, dielectric f0]) → (shininess,
 * specular, diffuse, reflectance), as documented at the top of this file. Colours are in
 * three's linear working space, where the shaders mix them too; `color` is not modified.
 */
export function roughnessToPhong(roughness: number, metalness: number, color: Color, f0?: Color): PhongEquivalent {
  const shininess = shininessFromRoughness(roughness);
  const reflectance = specularFromMetalness(color, metalness, f0);
  return {
    shininess,
    specular: reflectance.clone().multiplyScalar(highlightEnergy(shininess)),
    diffuse: diffuseFromMetalness(color, metalness),
    reflectance,
  };
}
