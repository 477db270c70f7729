import { cutoffWindow, distanceAttenuation } from './distanceAttenuation';
import { phongLight, type LightSums, type PhongOptions } from './phongModel';
import type { PackedLight } from './sceneLights';
import { spotAttenuation } from './spotAttenuation';
import { dot, scale, sub, type Vec3 } from '../vec3';

/** The kinds of a shape (its low two bits), as slPhongShapedLight reads them. */
export const SHAPE_KIND = { DirectionalLight: 0, PointLight: 1, SpotLight: 2 } as const;
/** The decay class (bits 2–3): 0, 1 and 2 exactly; anything else is read from the light. */
export const SHAPE_OTHER_DECAY = 3;
/** Bit 4: the light has a cut-off distance. */
export const SHAPE_CUTOFF = 16;

/**
 * The shape of a packed light (src/glsl/lighting/phongShapedLight.glsl states it): what a
 * program specialised to the scene may compile in for it — its kind, an exact decay of 0, 1
 * or 2, whether it has a cut-off. The layout is the GLSL's; the runtime reads it to choose a program.
 */
export function lightShape(L: PackedLight): number {
  const w = L.position[3];
  if (w < 0) return SHAPE_KIND.DirectionalLight;
  const kind = L.spot[0] === 0 && L.spot[1] === 0 && L.spot[2] === 0 && L.spot[3] === 1 ? SHAPE_KIND.PointLight : SHAPE_KIND.SpotLight;
  const decay = w === 0 || w === 1 || w === 2 ? w : SHAPE_OTHER_DECAY;
  return kind | (decay << 2) | (L.colorCutoff[3] !== 0 ? SHAPE_CUTOFF : 0);
}

/** Twin of slPhongShapedLight (src/glsl/lighting/phongShapedLight.glsl); the shadow factor is 1 (lit). */
export function phongShapedLight(sums: LightSums, shape: number, L: PackedLight, p: Vec3, n: Vec3, e: Vec3, shininess: number, o: PhongOptions): LightSums {
  const [x, y, z, w] = L.position;
  const [r, g, b, invCutoff] = L.colorCutoff;
  const kind = shape & 3;
  if (kind === SHAPE_KIND.DirectionalLight) return phongLight(sums, n, [x, y, z], e, [r, g, b], shininess, o);
  const toLight = sub([x, y, z], p);
  const invD = 1 / Math.sqrt(dot(toLight, toLight));
  const l = scale(toLight, invD);
  const decay = (shape >> 2) & 3;
  let k = [1, Math.min(invD, 100), Math.min(invD * invD, 100)][decay] ?? distanceAttenuation(1 / invD, 0, w);
  if (shape & SHAPE_CUTOFF) k *= cutoffWindow(invCutoff / invD);
  if (kind === SHAPE_KIND.SpotLight) k *= spotAttenuation(dot(l, [L.spot[0], L.spot[1], L.spot[2]]), 1, L.spot[3]);
  return phongLight(sums, n, l, e, scale([r, g, b], k), shininess, o);
}
