// slPhongShapedLight — slPhongPackedLight for a light whose shape is known when the shader is
// built: `shape` is a JS number (the layout of lightShape in src/reference/lighting/lightShape.ts),
// so the generated shader holds only the terms that shape leaves variable:
//   shape & 3: the kind, 0 directional, 1 point, 2 spot;
//   (shape >> 2) & 3: the decay, exactly 0, 1 or 2, or 3 for another (read from position.w);
//   shape & 16: a cut-off distance (colorCutoff.w is not 0).
// A directional light has no falloff, a point light no cone, no cut-off no window, and
// 1 / max(d^decay, 0.01) is 1, min(1/d, 100) or min(1/d², 100) for decays 0, 1 and 2 (no pow()).
// The packed vec4s mean what they mean to slPhongPackedLight.
// Twin: phongShapedLight in src/reference/lighting/lightShape.ts (GLSL sibling: src/glsl/lighting/phongShapedLight.glsl)
import { dot, float, inverseSqrt, min } from 'three/tsl';
import type { Float, FloatIn, Vec3, Vec4 } from './types';
import { slCutoffWindow } from './cutoffWindow';
import { slDistanceAttenuation } from './distanceAttenuation';
import { slPhongLight, type SlLightSums, type SlPhongOptions } from './phongLight';
import { slSpotAttenuation } from './spotAttenuation';

const CUTOFF = 16;

/** Throws unless `shape` is one lightShape can give: an integer 0–31 whose kind (bits 0–1) is not 3. */
function checkShape(shape: number): void {
  if (Number.isInteger(shape) && shape >= 0 && shape < 32 && (shape & 3) !== 3) return;
  throw new Error(
    `slPhongShapedLight: shape ${String(shape)} is not a light shape; allowed: an integer 0–31, kind (bits 0–1) 0 directional, 1 point or 2 spot, decay (bits 2–3) 0, 1, 2 or 3 for another, 16 for a cut-off`,
  );
}

/** 1 / max(d^decay, 0.01) for the shape's decay class, from 1/d and d². */
function falloff(decay: number, invD: Float, d2: Float, w: Float): Float {
  if (decay === 0) return float(1.0);
  if (decay === 1) return min(invD, 100.0);
  if (decay === 2) return min(invD.mul(invD), 100.0);
  return slDistanceAttenuation(d2.mul(invD), 0.0, w) as Float;
}

/** The unit vector l towards the light and its colour × intensity × attenuation × shadow at p. */
export function slShapedLightIncidence(shape: number, position: Vec4, colorCutoff: Vec4, spot: Vec4, shadow: FloatIn, p: Vec3): { l: Vec3; cl: Vec3 } {
  checkShape(shape);
  if ((shape & 3) === 0) return { l: position.xyz, cl: colorCutoff.xyz.mul(shadow) };
  const toLight = position.xyz.sub(p).toVar();
  const d2 = dot(toLight, toLight).toVar();
  const invD = inverseSqrt(d2).toVar();
  const l = toLight.mul(invD).toVar();
  let k = falloff((shape >> 2) & 3, invD, d2, position.w);
  if (shape & CUTOFF) k = k.mul(slCutoffWindow(d2.mul(invD).mul(colorCutoff.w)));
  // spot.xyz carries the cone's scale already, hence scale 1
  if ((shape & 3) === 2) k = k.mul(slSpotAttenuation(dot(l, spot.xyz), 1.0, spot.w));
  return { l, cl: colorCutoff.xyz.mul(k.mul(shadow)).toVar() };
}

export function slPhongShapedLight(
  sums: Pick<SlLightSums, 'diffuse' | 'specular'>,
  shape: number,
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
  const { l, cl } = slShapedLightIncidence(shape, position, colorCutoff, spot, shadow, p);
  slPhongLight(sums, n, l, e, cl, shininess, o);
}
