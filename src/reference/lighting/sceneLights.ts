import { dot, length, scale, sub, type Vec3 } from '../vec3';
import { distanceAttenuation } from './distanceAttenuation';
import { hemisphereAmbient } from './hemisphereAmbient';
import type { PackedLight, PackedLights } from './packLights';
import { phongLight, phongTerms, type LightSums, type PhongOptions, type PhongSurface, type PhongTerms } from './phongModel';
import { spotAttenuation } from './spotAttenuation';

/** Twin of phongPackedLight in src/glsl/lighting/sceneLights.glsl. */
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

/** Twin of phongSceneLights in src/glsl/lighting/sceneLights.glsl. */
export function phongSceneLights(s: PhongSurface, lights: PackedLights, p: Vec3, n: Vec3, e: Vec3, o: PhongOptions): PhongTerms {
  let sums: LightSums = { ambient: hemisphereAmbient(n, lights.ambient, lights.hemisphereGradient), diffuse: [0, 0, 0], specular: [0, 0, 0] };
  for (const L of lights.lights) sums = phongPackedLight(sums, L, p, n, e, s.shininess, o);
  return phongTerms(s, sums);
}
