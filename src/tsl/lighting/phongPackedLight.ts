// slPhongPackedLight — one directional, point or spot light in the packed form (three vec4s, the
// layout of PackedLight in src/reference/lighting/sceneLights.ts) added to the sums at point p:
//   position: xyz position, or unit direction towards a directional light; w decay, or −1 directional;
//   colorCutoff: rgb colour × intensity, a 1/cut-off (0: none);
//   spot: xyz the spot axis × the cone's scale, w its offset ((0, 0, 0, 1): no cone);
// every kind runs the same code, with no branch. slPackedLightIncidence is its first half (the
// light's direction and colour at p), which a LightingModel's direct() takes.
// Twin: phongPackedLight in src/reference/lighting/sceneLights.ts (GLSL sibling: src/glsl/lighting/phongPackedLight.glsl)
import { dot, inverseSqrt, step } from 'three/tsl';
import type { FloatIn, Vec3, Vec4 } from './types';
import { slDistanceAttenuation } from './distanceAttenuation';
import { slPhongLight, type SlLightSums, type SlPhongOptions } from './phongLight';
import { slSpotAttenuation } from './spotAttenuation';

/** The unit vector l towards the light and its colour × intensity × attenuation × shadow at p. */
export function slPackedLightIncidence(position: Vec4, colorCutoff: Vec4, spot: Vec4, shadow: FloatIn, p: Vec3): { l: Vec3; cl: Vec3 } {
  const toLight = position.xyz.sub(p.mul(step(0.0, position.w))).toVar();
  const d2 = dot(toLight, toLight);
  const invD = inverseSqrt(d2).toVar();
  const l = toLight.mul(invD).toVar();
  // spot.xyz carries the cone's scale already, hence scale 1
  const k = slDistanceAttenuation(d2.mul(invD), colorCutoff.w, position.w).mul(slSpotAttenuation(dot(l, spot.xyz), 1.0, spot.w));
  return { l, cl: colorCutoff.xyz.mul(k.mul(shadow)).toVar() };
}

export function slPhongPackedLight(
  sums: Pick<SlLightSums, 'diffuse' | 'specular'>,
  position: Vec4,
  colorCutoff: Vec4,
  spot: Vec4,
  shadow: FloatIn,
  p: Vec3,
  n: Vec3,
  e: Vec3,
  shininess: FloatIn,
  o: SlPhongOptions,
): void {
  const { l, cl } = slPackedLightIncidence(position, colorCutoff, spot, shadow, p);
  slPhongLight(sums, n, l, e, cl, shininess, o);
}
