import { add, length, scale, sub, dot, type Vec3 } from '../vec3';
import { distanceAttenuation } from './distanceAttenuation';
import { hemisphereIrradiance } from './hemisphereIrradiance';
import { phongBegin, phongLight, type PhongOptions, type PhongSurface, type PhongTerms } from './phongModel';
import { spotAttenuation } from './spotAttenuation';

/** Twin of src/glsl/lighting/sceneLights.glsl: the lights as the shader receives them, in the lighting space. */
export interface SceneLightsData {
  ambient: Vec3;
  directional: { direction: Vec3; color: Vec3 }[];
  point: { position: Vec3; color: Vec3; distance: number; decay: number }[];
  spot: { position: Vec3; direction: Vec3; color: Vec3; distance: number; decay: number; coneCos: number; penumbraCos: number }[];
  hemisphere: { direction: Vec3; skyColor: Vec3; groundColor: Vec3 }[];
}

export function phongSceneLights(s: PhongSurface, lights: SceneLightsData, p: Vec3, n: Vec3, e: Vec3, o: PhongOptions): PhongTerms {
  let ambient = lights.ambient;
  for (const h of lights.hemisphere) ambient = add(ambient, hemisphereIrradiance(n, h.direction, h.skyColor, h.groundColor));
  let t = phongBegin(s, ambient);
  for (const L of lights.directional) t = phongLight(t, s, n, L.direction, e, L.color, o);
  for (const L of lights.point) {
    const toLight = sub(L.position, p);
    const d = length(toLight);
    t = phongLight(t, s, n, scale(toLight, 1 / d), e, scale(L.color, distanceAttenuation(d, L.distance, L.decay)), o);
  }
  for (const L of lights.spot) {
    const toLight = sub(L.position, p);
    const d = length(toLight);
    const l = scale(toLight, 1 / d);
    const cone = spotAttenuation(L.coneCos, L.penumbraCos, dot(l, L.direction));
    t = phongLight(t, s, n, l, e, scale(L.color, cone * distanceAttenuation(d, L.distance, L.decay)), o);
  }
  return t;
}
