// The CPU side of the lit shaders: three's lights turned into the data slPhongSceneLights
// reads (a base ambient, a hemisphere gradient, one row of texels per light). Runtime code,
// not a twin: no GLSL function computes this. The layout it fills is the GLSL's, stated with
// the twins (PackedLight in src/reference/lighting/sceneLights.ts).
import type { Mat3 } from '../../reference/lighting/hemisphereAmbient';
import { lightShape } from '../../reference/lighting/lightShape';
import { PACKED_LIGHT_FLOATS, type PackedLight, type PackedLights } from '../../reference/lighting/sceneLights';
import type { Vec3 } from '../../reference/vec3';

/** Lights by kind, as three.js has them, already in the lighting space. Colours include intensity. */
export interface LightSet {
  ambient: Vec3;
  hemisphere: { direction: Vec3; skyColor: Vec3; groundColor: Vec3 }[];
  directional: { direction: Vec3; color: Vec3; shadowSlot?: number; name?: string }[];
  point: { position: Vec3; color: Vec3; distance: number; decay: number; shadowSlot?: number; name?: string; view?: Vec3 }[];
  spot: { position: Vec3; direction: Vec3; color: Vec3; distance: number; decay: number; coneCos: number; penumbraCos: number; shadowSlot?: number; name?: string; view?: Vec3 }[];
}

/**
 * A packed light and where it came from; `range` (the cut-off distance, 0 for none) and `view`
 * (its position in view space) are what clustered culling bins it by.
 */
export type SourcedLight = PackedLight & { kind: 'DirectionalLight' | 'PointLight' | 'SpotLight'; name?: string; range: number; view?: Vec3 };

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
 * list: first the lights every pixel reads (directional, point and spot lights of unlimited
 * range), then those of finite range, which clustered culling bins; `global` is how many
 * come first. Within each part the lights are in the order of their shapes (lightShape).
 */
export function packLights(set: LightSet): PackedLights & { lights: SourcedLight[]; global: number } {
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
  const point = set.point.map((p): SourcedLight => ({ kind: 'PointLight', name: p.name, position: [...p.position, decayOf(p.decay)], colorCutoff: [...p.color, inverseCutoff(p.distance)], spot: NO_CONE, shadowSlot: p.shadowSlot, range: p.distance, view: p.view }));
  const spot = set.spot.map((s): SourcedLight => {
    const [spotScale, spotOffset] = spotScaleOffset(s.coneCos, s.penumbraCos);
    const axis = unit(s.direction);
    const cone = [axis[0] * spotScale, axis[1] * spotScale, axis[2] * spotScale, spotOffset] as const;
    return { kind: 'SpotLight', name: s.name, position: [...s.position, decayOf(s.decay)], colorCutoff: [...s.color, inverseCutoff(s.distance)], spot: cone, shadowSlot: s.shadowSlot, range: s.distance, view: s.view };
  });
  const directional = set.directional.map((d): SourcedLight => ({ kind: 'DirectionalLight', name: d.name, position: [...unit(d.direction), -1], colorCutoff: [...d.color, 0], spot: NO_CONE, shadowSlot: d.shadowSlot, range: 0 }));
  const unlimited = (L: SourcedLight) => !(L.range > 0);
  // by shape within each list (a stable sort: the scene's order among equals), so that a
  // program made for the scene's shapes (lightFeatures.ts) serves every order of its lights
  const byShape = (a: SourcedLight, b: SourcedLight) => lightShape(a) - lightShape(b);
  const global = [...directional, ...point.filter(unlimited), ...spot.filter(unlimited)].sort(byShape);
  const finite = [...point, ...spot].filter((L) => !unlimited(L)).sort(byShape);
  return { ambient, hemisphereGradient: g as Mat3, lights: [...global, ...finite], global: global.length };
}

/** A light that adds exactly nothing anywhere: row 0 when there are none, so the shader's loop needs no guard. */
export const BLACK_LIGHT: PackedLight = { position: [0, 0, 1, -1], colorCutoff: [0, 0, 0, 0], spot: NO_CONE };

/**
 * Writes lights into rows of four RGBA texels, as slLightData holds them; returns how many
 * fitted. `noShadow` is the slot index that means "no shadow".
 */
export function writeLightTexels(lights: readonly PackedLight[], out: Float32Array, noShadow = 0): number {
  const n = Math.min(lights.length, Math.floor(out.length / PACKED_LIGHT_FLOATS));
  const rows = n > 0 ? (n < lights.length ? lights.slice(0, n) : lights) : [BLACK_LIGHT];
  rows.forEach((L, i) => {
    out.set(L.position, i * PACKED_LIGHT_FLOATS);
    out.set(L.colorCutoff, i * PACKED_LIGHT_FLOATS + 4);
    out.set(L.spot, i * PACKED_LIGHT_FLOATS + 8);
    out.set([L.shadowSlot ?? noShadow, 0, 0, 0], i * PACKED_LIGHT_FLOATS + 12);
  });
  return n;
}
