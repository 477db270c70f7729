import { Color } from 'three';

/**
 * From the metallic-roughness model of MeshStandardMaterial (and glTF) to the classic
 * model's shininess, specular and diffuse colours.
 *
 * Shininess — the Beckmann / Blinn-Phong equivalence of Walter et al., "Microfacet Models
 * for Refraction through Rough Surfaces" (EGSR 2007): a Blinn-Phong lobe of exponent
 * s has about the shape of a Beckmann distribution of width α when s = 2/α² − 2. three's
 * roughness is perceptual: its shaders square it, α = roughness² (Burley, "Physically Based
 * Shading at Disney", 2012), so that is what goes in. three's MeshPhongMaterial normalises
 * its lobe ((s/2 + 1)/π · (n·h)^s, bsdfs.glsl.js), which is what makes a lobe *shape*
 * match also an energy match. The result is clamped to [1, 1000]: below 1 the lobe is no
 * longer a highlight, above 1000 it is smaller than a pixel on any screen; roughness 0
 * (α = 0, s = ∞) gives the maximum.
 *
 * Colours — three's own split (lights_physical_fragment.glsl.js): the specular colour (F0)
 * is mix(F0_dielectric, color, metalness) and the diffuse colour is color × (1 − metalness).
 * A metal has a coloured highlight and no diffuse; a plastic a white (grey 0.04) highlight
 * over its colour: the lecture's "Designing Materials" slide.
 *
 * Worked values (roughness → shininess): 0 → 1000, 0.25 → 510, 0.5 → 30, √½ → 6, 1 → 1.
 */

/** F0 of a dielectric of index of refraction 1.5, the one three and glTF assume: ((1.5 − 1)/(1.5 + 1))². */
export const DIELECTRIC_F0 = 0.04;
/** The smallest shininess returned: a lobe wider than this is no longer a highlight. */
export const MIN_SHININESS = 1;
/** The largest shininess returned (roughness 0): a sharper lobe is below a pixel anyway. */
export const MAX_SHININESS = 1000;

/** The classic model's three values for one metallic-roughness surface. */
export interface PhongEquivalent {
  shininess: number;
  specular: Color;
  diffuse: Color;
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
 * Specular colour: mix(f0, color, metalness) (metalness clamped to [0, 1]). A metal's
 * highlight has its colour; a dielectric's is f0 (grey 0.04 by default). A new Color.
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
 * specular, diffuse), as documented at the top of this file. Colours are in three's
 * linear working space, where the shaders mix them too; `color` is not modified.
 */
export function roughnessToPhong(roughness: number, metalness: number, color: Color, f0?: Color): PhongEquivalent {
  return {
    shininess: shininessFromRoughness(roughness),
    specular: specularFromMetalness(color, metalness, f0),
    diffuse: diffuseFromMetalness(color, metalness),
  };
}
