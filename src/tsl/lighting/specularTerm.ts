// slSpecularTerm — the lecture's highlight s: Phong's (e·r)^p for model 'phong', else Blinn's (n·h)^p.
// The model is chosen when the shader is built (the GLSL's SL_SPECULAR_PHONG define), not per pixel.
// Twin: specularTerm in src/reference/lighting/phongModel.ts (GLSL sibling: src/glsl/lighting/specularTerm.glsl)
import { slBlinnSpecular } from './blinnSpecular';
import { slPhongSpecular } from './phongSpecular';
import type { Float, FloatIn, Vec3 } from './types';

export type SpecularModel = 'blinn' | 'phong';

export const slSpecularTerm = (n: Vec3, l: Vec3, e: Vec3, p: FloatIn, model: SpecularModel = 'blinn'): Float =>
  (model === 'phong' ? slPhongSpecular(n, l, e, p) : slBlinnSpecular(n, l, e, p)) as Float;
