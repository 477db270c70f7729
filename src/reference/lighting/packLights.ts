import { add, normalize, scale, sub, type Vec3 } from '../vec3';
import { inverseCutoff } from './distanceAttenuation';
import type { Mat3 } from './hemisphereAmbient';
import { NO_SPOT, spotScaleOffset } from './spotAttenuation';

/** Lights by kind, as three.js has them, already in the lighting space. Colours include intensity. */
export interface LightSet {
  ambient: Vec3;
  hemisphere: { direction: Vec3; skyColor: Vec3; groundColor: Vec3 }[];
  directional: { direction: Vec3; color: Vec3; shadowSlot?: number }[];
  point: { position: Vec3; color: Vec3; distance: number; decay: number; shadowSlot?: number }[];
  spot: { position: Vec3; direction: Vec3; color: Vec3; distance: number; decay: number; coneCos: number; penumbraCos: number; shadowSlot?: number }[];
}

/** One directional, point or spot light in the shader's shared form: its three texels (see sceneLights.glsl). */
export interface PackedLight {
  /** xyz position, or unit direction towards a directional light; w decay, or −1 for directional. */
  position: readonly [number, number, number, number];
  /** rgb colour × intensity; a 1/cut-off distance (0: none). */
  colorCutoff: readonly [number, number, number, number];
  /** xyz spot axis × cone scale; w cone offset (NO_CONE for a light with no cone). */
  spot: readonly [number, number, number, number];
  /** The light's shadow slot (runtime data, not maths: see src/materials/lighting/shadowSlots.ts); absent for none. */
  shadowSlot?: number;
}

/** w of a point or spot light: a negative decay (three allows it, light growing with distance) would read as directional; it is taken as 0. */
const decayOf = (decay: number): number => Math.max(decay, 0);

/** The spot texel of a light with no cone: scale 0 and offset 1 let every direction through (NO_SPOT). */
export const NO_CONE = [0, 0, 0, NO_SPOT[1]] as const;

/** Floats per packed light: four RGBA texels (the fourth holds the shadow slot). */
export const PACKED_LIGHT_FLOATS = 16;

/** What src/glsl/lighting/sceneLights.glsl receives. */
export interface PackedLights {
  ambient: Vec3;
  hemisphereGradient: Mat3;
  lights: PackedLight[];
}

/** Folds ambient and hemisphere lights into base + gradient·n and packs the rest into one list. */
export function packLights(set: LightSet): PackedLights {
  let ambient = set.ambient;
  const g = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (const h of set.hemisphere) {
    ambient = add(ambient, scale(add(h.skyColor, h.groundColor), 0.5));
    const half = scale(sub(h.skyColor, h.groundColor), 0.5);
    const up = normalize(h.direction);
    // column j of the outer product half ⊗ up is half · up[j]
    for (let j = 0; j < 3; j++) for (let i = 0; i < 3; i++) g[j * 3 + i] += half[i] * up[j];
  }
  const lights: PackedLight[] = [
    ...set.directional.map((d) => ({ position: [...normalize(d.direction), -1] as const, colorCutoff: [...d.color, 0] as const, spot: NO_CONE, shadowSlot: d.shadowSlot })),
    ...set.point.map((p) => ({ position: [...p.position, decayOf(p.decay)] as const, colorCutoff: [...p.color, inverseCutoff(p.distance)] as const, spot: NO_CONE, shadowSlot: p.shadowSlot })),
    ...set.spot.map((s) => {
      const [spotScale, spotOffset] = spotScaleOffset(s.coneCos, s.penumbraCos);
      return { position: [...s.position, decayOf(s.decay)] as const, colorCutoff: [...s.color, inverseCutoff(s.distance)] as const, spot: [...scale(normalize(s.direction), spotScale), spotOffset] as const, shadowSlot: s.shadowSlot };
    }),
  ];
  return { ambient, hemisphereGradient: g, lights };
}

/** A light that adds exactly nothing anywhere: row 0 when there are none, so the shader's loop needs no guard. */
export const BLACK_LIGHT: PackedLight = { position: [0, 0, 1, -1], colorCutoff: [0, 0, 0, 0], spot: NO_CONE };

/**
 * Writes lights into rows of four RGBA texels, as slLightData holds them; returns how many
 * fitted. `noShadow` is the slot index that means "no shadow".
 */
export function writeLightTexels(lights: readonly PackedLight[], out: Float32Array, noShadow = 0): number {
  const n = Math.min(lights.length, Math.floor(out.length / PACKED_LIGHT_FLOATS));
  const rows = n > 0 ? lights.slice(0, n) : [BLACK_LIGHT];
  rows.forEach((L, i) => {
    out.set(L.position, i * PACKED_LIGHT_FLOATS);
    out.set(L.colorCutoff, i * PACKED_LIGHT_FLOATS + 4);
    out.set(L.spot, i * PACKED_LIGHT_FLOATS + 8);
    out.set([L.shadowSlot ?? noShadow, 0, 0, 0], i * PACKED_LIGHT_FLOATS + 12);
  });
  return n;
}
