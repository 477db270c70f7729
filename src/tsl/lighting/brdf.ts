// slDiffuseBrdf / slSpecularBrdf — the model's reflectance factors: the lecture's ('classic') takes
// c_d and the specular sum × c_s as they are; three's ('three') divides c_d by π (BRDF_Lambert)
// and has c_s inside its specular sum already. The brdf is chosen when the shader is built.
// Twins: diffuseBrdf, specularBrdf in src/reference/lighting/brdf.ts (GLSL siblings: src/glsl/lighting/*Brdf.glsl)
import type { Vec3 } from './types';

export type Brdf = 'classic' | 'three';

export const slDiffuseBrdf = (color: Vec3, brdf: Brdf = 'classic'): Vec3 => (brdf === 'three' ? color.mul(1 / Math.PI) : color);

export const slSpecularBrdf = (sum: Vec3, specularColor: Vec3, brdf: Brdf = 'classic'): Vec3 => (brdf === 'three' ? sum : sum.mul(specularColor));
