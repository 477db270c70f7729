import { scale, type Vec3 } from '../vec3';

/** Which reflectance the model uses: the lecture's ('classic') or MeshPhongMaterial's ('three'). */
export type Brdf = 'classic' | 'three';

/** Twin of slDiffuseBrdf (src/glsl/lighting/diffuseBrdf.glsl): c_d itself, or three's BRDF_Lambert c_d/π. */
export const diffuseBrdf = (color: Vec3, brdf: Brdf): Vec3 => (brdf === 'three' ? scale(color, 1 / Math.PI) : color);

/**
 * Twin of slSpecularBrdf (src/glsl/lighting/specularBrdf.glsl): the lights' specular sum times
 * c_s ('classic'), or the sum as it is ('three': three's BRDF_BlinnPhong has c_s inside it).
 */
export const specularBrdf = (sum: Vec3, specularColor: Vec3, brdf: Brdf): Vec3 =>
  brdf === 'three' ? sum : [sum[0] * specularColor[0], sum[1] * specularColor[1], sum[2] * specularColor[2]];
