import { dot, length, scale, sub, type Vec3 } from '../vec3';
import { distanceAttenuation } from './distanceAttenuation';
import { hemisphereAmbient } from './hemisphereAmbient';
import type { PackedLights } from './packLights';
import { phongLight, phongTerms, type LightSums, type PhongOptions, type PhongSurface, type PhongTerms } from './phongModel';
import { spotAttenuation } from './spotAttenuation';

/** Twin of src/glsl/lighting/sceneLights.glsl. */
export function phongSceneLights(s: PhongSurface, lights: PackedLights, p: Vec3, n: Vec3, e: Vec3, o: PhongOptions): PhongTerms {
  let sums: LightSums = { ambient: hemisphereAmbient(n, lights.ambient, lights.hemisphereGradient), diffuse: [0, 0, 0], specular: [0, 0, 0] };
  for (const L of lights.lights) {
    const [x, y, z, w] = L.position;
    const toLight = sub([x, y, z], scale(p, w));
    const d = length(toLight);
    const l = scale(toLight, 1 / d);
    const [cutoff, decay, coneCos, penumbraCos] = L.falloff;
    const k = distanceAttenuation(d, cutoff, decay) * spotAttenuation(coneCos, penumbraCos, dot(l, L.axis));
    sums = phongLight(sums, n, l, e, scale(L.color, k), s.shininess, o);
  }
  return phongTerms(s, sums);
}
