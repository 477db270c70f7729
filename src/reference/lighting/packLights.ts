import { add, normalize, scale, sub, type Vec3 } from '../vec3';
import { inverseCutoff } from './distanceAttenuation';
import type { Mat3 } from './hemisphereAmbient';
import { NO_SPOT, spotScaleOffset } from './spotAttenuation';

/** Lights by kind, as three.js has them, already in the lighting space. Colours include intensity. */
export interface LightSet {
  ambient: Vec3;
  hemisphere: { direction: Vec3; skyColor: Vec3; groundColor: Vec3 }[];
  directional: { direction: Vec3; color: Vec3 }[];
  point: { position: Vec3; color: Vec3; distance: number; decay: number }[];
  spot: { position: Vec3; direction: Vec3; color: Vec3; distance: number; decay: number; coneCos: number; penumbraCos: number }[];
}

/** One directional, point or spot light in the shader's shared form (see sceneLights.glsl). */
export interface PackedLight {
  position: readonly [number, number, number, number];
  color: Vec3;
  axis: Vec3;
  /** (1/cut-off or 0, decay, spot scale, spot offset): see sceneLights.glsl. */
  falloff: readonly [number, number, number, number];
}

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
    ...set.directional.map((d) => ({ position: [...normalize(d.direction), 0] as const, color: d.color, axis: [0, 0, 1] as Vec3, falloff: [0, 0, ...NO_SPOT] as const })),
    ...set.point.map((p) => ({ position: [...p.position, 1] as const, color: p.color, axis: [0, 0, 1] as Vec3, falloff: [inverseCutoff(p.distance), p.decay, ...NO_SPOT] as const })),
    ...set.spot.map((s) => ({
      position: [...s.position, 1] as const,
      color: s.color,
      axis: normalize(s.direction),
      falloff: [inverseCutoff(s.distance), s.decay, ...spotScaleOffset(s.coneCos, s.penumbraCos)] as const,
    })),
  ];
  return { ambient, hemisphereGradient: g, lights };
}
