// slPhongLight — adds one light to the sums, in the lecture's model (brdf 'classic'): arriving from
// unit direction l with colour × intensity cl, at unit normal n and unit eye vector e, shininess p:
//   diffuse += max(n·l, 0)·cl, specular += s·cl (s: slSpecularTerm of the model).
// twoSided turns n towards the light (the lecture's |n·l|). The sums are TSL variables (toVar()),
// so a loop over lights adds into them. brdf 'three' is three's own PhongLightingModel.
// Twin: phongLight in src/reference/lighting/phongModel.ts (GLSL sibling: src/glsl/lighting/phongLight.glsl)
import { faceForward } from 'three/tsl';
import type { FloatIn, Vec3 } from './types';
import { slLambert } from './lambert';
import { slSpecularTerm, type SpecularModel } from './specularTerm';

/** Twin of SlLightSums (src/glsl/lighting/lightSums.glsl): assignable vec3 nodes. */
export interface SlLightSums {
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
}

export interface SlPhongOptions {
  specularModel: SpecularModel;
  twoSided: boolean;
}

export function slPhongLight(sums: Pick<SlLightSums, 'diffuse' | 'specular'>, n: Vec3, l: Vec3, e: Vec3, cl: Vec3, p: FloatIn, o: SlPhongOptions): void {
  const nn = o.twoSided ? faceForward(n, l.negate(), n) : n;
  sums.diffuse.addAssign(slLambert(nn, l).mul(cl));
  sums.specular.addAssign(slSpecularTerm(nn, l, e, p, o.specularModel).mul(cl));
}
