import { add, faceforward, mul, scale, type Vec3 } from '../vec3';
import { blinnSpecular } from './blinnSpecular';
import { lambert } from './lambert';
import { phongSpecular } from './phongSpecular';

/** Twin of src/glsl/lighting/phongModel.glsl. Colours are linear RGB. */
export interface PhongSurface {
  emissive: Vec3;
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
  shininess: number;
}
export interface PhongTerms {
  scaled: Vec3;
  add: Vec3;
}
export interface PhongOptions {
  specularModel: 'blinn' | 'phong';
  twoSided: boolean;
}

export const phongBegin = (s: PhongSurface, ambientLight: Vec3): PhongTerms => ({ scaled: mul(s.ambient, ambientLight), add: s.emissive });

export const specularTerm = (n: Vec3, l: Vec3, e: Vec3, p: number, model: PhongOptions['specularModel']): number =>
  model === 'phong' ? phongSpecular(n, l, e, p) : blinnSpecular(n, l, e, p);

export function phongLight(t: PhongTerms, s: PhongSurface, n: Vec3, l: Vec3, e: Vec3, cl: Vec3, o: PhongOptions): PhongTerms {
  const nn = o.twoSided ? faceforward(n, scale(l, -1), n) : n;
  return {
    scaled: add(t.scaled, mul(scale(cl, lambert(nn, l)), s.diffuse)),
    add: add(t.add, mul(scale(cl, specularTerm(nn, l, e, s.shininess, o.specularModel)), s.specular)),
  };
}

export const phongColor = (t: PhongTerms, surface: Vec3): Vec3 => add(t.add, mul(t.scaled, surface));
