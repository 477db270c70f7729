import { add, faceforward, mul, scale, type Vec3 } from '../vec3';
import { blinnSpecular } from './blinnSpecular';
import { lambert } from './lambert';
import { phongSpecular } from './phongSpecular';

/** A surface of the lecture's model. Colours are linear RGB. */
export interface PhongSurface {
  emissive: Vec3;
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
  shininess: number;
}
/** Twin of the struct SlLightSums (src/glsl/lighting/lightSums.glsl). */
export interface LightSums {
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
}
/** The colour as c = add + scaled · surface (the surface colour: map, vertex colour, pattern). */
export interface PhongTerms {
  scaled: Vec3;
  add: Vec3;
}
export interface PhongOptions {
  specularModel: 'blinn' | 'phong';
  twoSided: boolean;
}

/** Twin of slSpecularTerm (src/glsl/lighting/specularTerm.glsl): the model picks Phong's or Blinn's highlight. */
export const specularTerm = (n: Vec3, l: Vec3, e: Vec3, p: number, model: PhongOptions['specularModel']): number =>
  model === 'phong' ? phongSpecular(n, l, e, p) : blinnSpecular(n, l, e, p);

/** Twin of slPhongLight (src/glsl/lighting/phongLight.glsl), brdf 'classic': one light added to the sums. */
export function phongLight(sums: LightSums, n: Vec3, l: Vec3, e: Vec3, cl: Vec3, p: number, o: PhongOptions): LightSums {
  const nn = o.twoSided ? faceforward(n, scale(l, -1), n) : n;
  return {
    ambient: sums.ambient,
    diffuse: add(sums.diffuse, scale(cl, lambert(nn, l))),
    specular: add(sums.specular, scale(cl, specularTerm(nn, l, e, p, o.specularModel))),
  };
}

/** What the material does with the sums (litShaders.ts, through three's reflectedLight), brdf 'classic'. */
export const phongTerms = (s: PhongSurface, sums: LightSums): PhongTerms => ({
  scaled: add(mul(s.ambient, sums.ambient), mul(s.diffuse, sums.diffuse)),
  add: add(s.emissive, mul(s.specular, sums.specular)),
});

export const phongColor = (t: PhongTerms, surface: Vec3): Vec3 => add(t.add, mul(t.scaled, surface));
