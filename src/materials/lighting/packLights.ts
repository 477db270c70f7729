// The CPU side of the lit shaders: three's lights turned into the data slPhongSceneLights
// reads (a base ambient, a hemisphere gradient, one row of texels per light). Runtime code,
// not a twin: no GLSL function computes this. The layout it fills is the GLSL's, stated with
// the twins (PackedLight in src/reference/lighting/sceneLights.ts).
import type { Mat3 } from '../../reference/lighting/hemisphereAmbient';
import { PACKED_LIGHT_FLOATS, type PackedLight, type PackedLights } from '../../reference/lighting/sceneLights';
import type { Vec3 } from '../../reference/vec3';

/** Lights by kind, as three.js has them, already in the lighting space. Colours include intensity. */
export interface LightSet {
  ambient: Vec3;
  hemisphere: { direction: Vec3; skyColor: Vec3; groundColor: Vec3 }[];
  directional: { direction: Vec3; color: Vec3; shadowSlot?: number; name?: string }[];
  point: { position: Vec3; color: Vec3; distance: number; decay: number; shadowSlot?: number; name?: string }[];
  spot: { position: Vec3; direction: Vec3; color: Vec3; distance: number; decay: number; coneCos: number; penumbraCos: number; shadowSlot?: number; name?: string }[];
}

/** A packed light and where it came from (for the warning that names the lights dropped). */
export type SourcedLight = PackedLight & { kind: 'DirectionalLight' | 'PointLight' | 'SpotLight'; name?: string };

const unit = (v: Vec3): Vec3 => {
  const k = 1 / Math.hypot(v[0], v[1], v[2]);
  return [v[0] * k, v[1] * k, v[2] * k];
};

/** 1/cutoff as slDistanceAttenuation takes it: 0 for three's "distance 0 = no cut-off". */
export const inverseCutoff = (distance: number): number => (distance > 0 ? 1 / distance : 0);

/**
 * scale and offset that make slSpotAttenuation(cos, scale, offset) three's cone
 * smoothstep(coneCos, penumbraCos, cos). A penumbra of 0 (equal edges, where GLSL's
 * smoothstep is undefined) becomes a hard edge.
 */
export function spotScaleOffset(coneCos: number, penumbraCos: number): [number, number] {
  const scale = 1 / Math.max(penumbraCos - coneCos, 1e-6);
  return [scale, -coneCos * scale];
}

/** w of a point or spot light: a negative decay (three allows it, light growing with distance) would read as directional; it is taken as 0. */
const decayOf = (decay: number): number => Math.max(decay, 0);

/** The spot texel of a light with no cone: scale 0 and offset 1 let every direction through. */
export const NO_CONE = [0, 0, 0, 1] as const;

/**
 * Folds ambient and hemisphere lights into base + gradient·n and packs the rest into one
 * list, in this order: directional, point, spot (so past MAX_LIGHTS spot lights go first).
 */
export function packLights(set: LightSet): PackedLights & { lights: SourcedLight[] } {
  const ambient: [number, number, number] = [...set.ambient];
  const g = [0, 0, 0, 0, 0, 0, 0, 0, 0];
  for (const h of set.hemisphere) {
    const up = unit(h.direction);
    for (let i = 0; i < 3; i++) {
      ambient[i] += 0.5 * (h.skyColor[i] + h.groundColor[i]);
      // column j of the outer product (sky − ground)/2 ⊗ up is that half-difference · up[j]
      for (let j = 0; j < 3; j++) g[j * 3 + i] += 0.5 * (h.skyColor[i] - h.groundColor[i]) * up[j];
    }
  }
  const lights: SourcedLight[] = [
    ...set.directional.map((d) => ({ kind: 'DirectionalLight' as const, name: d.name, position: [...unit(d.direction), -1] as const, colorCutoff: [...d.color, 0] as const, spot: NO_CONE, shadowSlot: d.shadowSlot })),
    ...set.point.map((p) => ({ kind: 'PointLight' as const, name: p.name, position: [...p.position, decayOf(p.decay)] as const, colorCutoff: [...p.color, inverseCutoff(p.distance)] as const, spot: NO_CONE, shadowSlot: p.shadowSlot })),
    ...set.spot.map((s) => {
      const [spotScale, spotOffset] = spotScaleOffset(s.coneCos, s.penumbraCos);
      const axis = unit(s.direction);
      const spot = [axis[0] * spotScale, axis[1] * spotScale, axis[2] * spotScale, spotOffset] as const;
      return { kind: 'SpotLight' as const, name: s.name, position: [...s.position, decayOf(s.decay)] as const, colorCutoff: [...s.color, inverseCutoff(s.distance)] as const, spot, shadowSlot: s.shadowSlot };
    }),
  ];
  return { ambient, hemisphereGradient: g as Mat3, lights };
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

/** "2 SpotLight ("rim", "key"), 1 PointLight": the lights past `kept`, by kind, with their names where they have one. */
export function describeDropped(lights: readonly SourcedLight[], kept: number): string {
  const byKind = new Map<string, string[]>();
  for (const L of lights.slice(kept)) {
    const names = byKind.get(L.kind) ?? [];
    names.push(L.name ?? '');
    byKind.set(L.kind, names);
  }
  return [...byKind].map(([kind, names]) => {
    const named = names.filter((s) => s !== '').map((s) => JSON.stringify(s));
    return `${names.length} ${kind}${named.length ? ` (${named.join(', ')})` : ''}`;
  }).join(', ');
}
