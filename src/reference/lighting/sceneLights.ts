import { dot, length, scale, sub, type Vec3 } from '../vec3';
import { distanceAttenuation } from './distanceAttenuation';
import { hemisphereAmbient } from './hemisphereAmbient';
import type { Mat3 } from './hemisphereAmbient';
import { phongLight, phongTerms, type LightSums, type PhongOptions, type PhongSurface, type PhongTerms } from './phongModel';
import { spotAttenuation } from './spotAttenuation';

/**
 * One directional, point or spot light in the shader's shared form: the texels
 * slPhongPackedLight takes (src/glsl/lighting/phongPackedLight.glsl states their meaning).
 * The layout is the GLSL's; the runtime that fills it is src/materials/lighting/packLights.ts.
 */
export interface PackedLight {
  /** xyz position, or unit direction towards a directional light; w decay (≥ 0), or −1 for directional. */
  position: readonly [number, number, number, number];
  /** rgb colour × intensity; a 1/cut-off distance (0: none). */
  colorCutoff: readonly [number, number, number, number];
  /** xyz spot axis × cone scale; w cone offset ((0, 0, 0, 1) for a light with no cone). */
  spot: readonly [number, number, number, number];
  /** The light's shadow slot (runtime data, not maths: see src/materials/lighting/shadowSlots.ts); absent for none. */
  shadowSlot?: number;
}

/** Floats per light in slLightData, as slPhongLightSlot fetches them: four RGBA texels (position, colorCutoff, spot, shadow slot). */
export const PACKED_LIGHT_FLOATS = 16;

/** What slPhongSceneLights (src/glsl/lighting/phongSceneLights.glsl) receives. */
export interface PackedLights {
  ambient: Vec3;
  hemisphereGradient: Mat3;
  lights: PackedLight[];
}

/** Twin of slPhongPackedLight (src/glsl/lighting/phongPackedLight.glsl); the shadow factor is 1 (lit). */
export function phongPackedLight(sums: LightSums, L: PackedLight, p: Vec3, n: Vec3, e: Vec3, shininess: number, o: PhongOptions): LightSums {
  const [x, y, z, w] = L.position;
  const toLight = sub([x, y, z], scale(p, w >= 0 ? 1 : 0));
  const d = length(toLight);
  const l = scale(toLight, 1 / d);
  const [r, g, b, invCutoff] = L.colorCutoff;
  const [sx, sy, sz, spotOffset] = L.spot;
  const k = distanceAttenuation(d, invCutoff, w) * spotAttenuation(dot(l, [sx, sy, sz]), 1, spotOffset);
  return phongLight(sums, n, l, e, scale([r, g, b], k), shininess, o);
}

/**
 * Twin of slPhongLightSlot (src/glsl/lighting/phongLightSlot.glsl): light number i of the light
 * texture's floats (four RGBA texels a light, as src/materials/lighting/packLights.ts writes them) added to the sums.
 * shadowOf(slot) is the slot's shadow factor (1: no shadow).
 */
export function phongLightSlot(sums: LightSums, texels: ArrayLike<number>, i: number, p: Vec3, n: Vec3, e: Vec3, shininess: number, o: PhongOptions, shadowOf: (slot: number) => number = () => 1): LightSums {
  const at = (t: number) => Array.from({ length: 4 }, (_, c) => texels[i * PACKED_LIGHT_FLOATS + t * 4 + c]) as [number, number, number, number];
  const shadow = shadowOf(at(3)[0]);
  const [r, g, b, cutoff] = at(1);
  return phongPackedLight(sums, { position: at(0), colorCutoff: [r * shadow, g * shadow, b * shadow, cutoff], spot: at(2) }, p, n, e, shininess, o);
}

/** Twin of slPhongSceneLights (src/glsl/lighting/phongSceneLights.glsl), with the material's phongTerms applied. */
export function phongSceneLights(s: PhongSurface, lights: PackedLights, p: Vec3, n: Vec3, e: Vec3, o: PhongOptions): PhongTerms {
  let sums: LightSums = { ambient: hemisphereAmbient(n, lights.ambient, lights.hemisphereGradient), diffuse: [0, 0, 0], specular: [0, 0, 0] };
  for (const L of lights.lights) sums = phongPackedLight(sums, L, p, n, e, s.shininess, o);
  return phongTerms(s, sums);
}
