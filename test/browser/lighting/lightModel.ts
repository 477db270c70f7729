// The oracle's own light model, sharing no code with the library (no packing, no twins):
// each of three's lights read from the light object's own properties and given its
// contribution as the lecture (lecture-shaders.md) and three.js (lights_pars_begin,
// WebGLLights) define it, then the lecture's local model summed over them.
import {
  Color,
  DirectionalLight,
  MeshPhongMaterial,
  PointLight,
  Vector3,
  type AmbientLight,
  type Camera,
  type ColorRepresentation,
  type HemisphereLight,
  type Light,
  type SpotLight,
} from 'three';
import { add, dot, mul, normalize, saturate, scale, sub, type Vec3 } from './vec';

/** What one light brings to a surface point: the unit vector towards it, and colour × intensity × attenuation. */
export interface Incident {
  l: Vec3;
  radiance: Vec3;
}

/** The lights of a scene, as the model uses them. */
export interface ModelLights {
  /** l_a at unit normal n: Σ AmbientLight colour × intensity, + Σ HemisphereLight mix(ground, sky, 0.5·n·up + 0.5). */
  ambient(n: Vec3): Vec3;
  /** Every directional, point and spot light at point p (world space). */
  incident(p: Vec3): Incident[];
}

const rgb = (c: Color, k: number): Vec3 => [c.r * k, c.g * k, c.b * k];
const worldPosition = (o: Light | Light['parent']): Vec3 => {
  o!.updateMatrixWorld(true);
  const v = o!.getWorldPosition(new Vector3());
  return [v.x, v.y, v.z];
};

// three's getDistanceAttenuation: 1/max(d^decay, 0.01), times (1 − (d/cutoff)⁴)² clamped, where a cut-off is set.
function distanceAttenuation(d: number, cutoff: number, decay: number): number {
  const falloff = 1 / Math.max(Math.pow(d, decay), 0.01);
  return cutoff > 0 ? falloff * Math.pow(saturate(1 - Math.pow(d / cutoff, 4)), 2) : falloff;
}

// three's getSpotAttenuation: smoothstep(cos(angle), cos(angle·(1 − penumbra)), cos of the angle off the axis);
// with no penumbra GLSL's smoothstep is undefined, and a hard edge is what the cone means.
function spotAttenuation(s: SpotLight, angleCos: number): number {
  const outer = Math.cos(s.angle);
  const inner = Math.cos(s.angle * (1 - s.penumbra));
  if (inner <= outer) return angleCos >= outer ? 1 : 0;
  const t = saturate((angleCos - outer) / (inner - outer));
  return t * t * (3 - 2 * t);
}

/** One directional, point or spot light's contribution at p; null for ambient and hemisphere lights. */
function incidentOf(light: Light): ((p: Vec3) => Incident) | null {
  const color = rgb(light.color, light.intensity);
  const at = worldPosition(light);
  if ((light as DirectionalLight).isDirectionalLight) {
    const l = normalize(sub(at, worldPosition((light as DirectionalLight).target)));
    return () => ({ l, radiance: color });
  }
  if (!(light as PointLight).isPointLight && !(light as SpotLight).isSpotLight) return null;
  const { distance, decay } = light as PointLight;
  const spot = (light as SpotLight).isSpotLight ? (light as SpotLight) : null;
  // three's spot direction: from the target towards the light
  const axis = spot ? normalize(sub(at, worldPosition(spot.target))) : null;
  return (p) => {
    const toLight = sub(at, p);
    const d = Math.hypot(...toLight);
    const l = scale(toLight, 1 / d);
    const cone = spot && axis ? spotAttenuation(spot, dot(l, axis)) : 1;
    return { l, radiance: scale(color, distanceAttenuation(d, distance, decay) * cone) };
  };
}

/** The visible lights (three ignores the others) as the model's terms. */
export function modelLights(lights: readonly Light[]): ModelLights {
  const visible = lights.filter((l) => l.visible);
  let flat: Vec3 = [0, 0, 0];
  const hemispheres: { up: Vec3; sky: Vec3; ground: Vec3 }[] = [];
  for (const l of visible) {
    if ((l as AmbientLight).isAmbientLight) flat = add(flat, rgb(l.color, l.intensity));
    const h = l as HemisphereLight;
    if (h.isHemisphereLight) hemispheres.push({ up: normalize(worldPosition(h)), sky: rgb(h.color, h.intensity), ground: rgb(h.groundColor, h.intensity) });
  }
  const direct = visible.map(incidentOf).filter((f) => f !== null);
  return {
    ambient: (n) =>
      hemispheres.reduce((sum, h) => {
        const w = 0.5 * dot(n, h.up) + 0.5;
        return add(sum, add(scale(h.ground, 1 - w), scale(h.sky, w)));
      }, flat),
    incident: (p) => direct.map((f) => f(p)),
  };
}

/**
 * A material's fixed light as the three light it stands for: a 'view' light placed by the
 * camera's matrixWorld, a directional one at its direction with its target at the origin.
 * Defaults as FIXED_LIGHT_SCHEMA states them (directional, 'view', towards +z, white, 1, no cut-off, decay 2).
 */
export function fixedLightAsThree(f: Record<string, unknown>, camera: Camera): Light {
  const color = new Color((f.color ?? 0xffffff) as ColorRepresentation);
  const intensity = (f.intensity ?? 1) as number;
  const inView = (f.frame ?? 'view') === 'view';
  camera.updateMatrixWorld(true);
  if (f.type === 'point') {
    const l = new PointLight(color, intensity, (f.distance ?? 0) as number, (f.decay ?? 2) as number);
    l.position.fromArray((f.position ?? [0, 0, 5]) as number[]);
    if (inView) l.position.applyMatrix4(camera.matrixWorld);
    return l;
  }
  const l = new DirectionalLight(color, intensity);
  l.position.fromArray((f.direction ?? [0, 0, 1]) as number[]);
  if (inView) l.position.transformDirection(camera.matrixWorld);
  return l;
}

/** A surface of the lecture's model, linear RGB, from PhongModelMaterial options (three's names and defaults). */
export interface ModelSurface {
  emissive: Vec3;
  ambient: Vec3;
  diffuse: Vec3;
  specular: Vec3;
  shininess: number;
  specularModel: 'blinn' | 'phong';
  twoSided: boolean;
}

export function modelSurface(options: Record<string, unknown>): ModelSurface {
  // three's MeshPhongMaterial gives the defaults; ambient null means the diffuse colour, as in three
  const three = new MeshPhongMaterial();
  const lin = (v: unknown, fallback: Color): Vec3 => rgb(v === undefined ? fallback : new Color(v as ColorRepresentation), 1);
  const diffuse = lin(options.diffuse ?? options.color, three.color);
  return {
    emissive: lin(options.emissive, three.emissive),
    ambient: options.ambient === undefined || options.ambient === null ? diffuse : lin(options.ambient, three.color),
    diffuse,
    specular: lin(options.specular, three.specular),
    shininess: (options.shininess ?? three.shininess) as number,
    specularModel: (options.specularModel ?? 'blinn') as ModelSurface['specularModel'],
    twoSided: (options.twoSided ?? false) as boolean,
  };
}

/**
 * The lecture's local model at p (unit normal n, unit vector e to the eye), linear RGB:
 *   c = c_e + tint·(c_a·l_a + c_d·Σ max(n·l, 0)·c_light) + c_s·Σ s·c_light,
 *   s = max(n·h, 0)^p (Blinn, h = normalize(l + e)) or max(e·r, 0)^p (Phong, r = reflect(−l, n)), 0 where n·l ≤ 0.
 * tint is the surface colour (vertex colour, map). twoSided lights the side facing the light (n turned to it).
 */
export function shadeModel(s: ModelSurface, lights: ModelLights, p: Vec3, n: Vec3, e: Vec3, tint: Vec3 = [1, 1, 1]): Vec3 {
  let diffuse: Vec3 = [0, 0, 0];
  let specular: Vec3 = [0, 0, 0];
  for (const { l, radiance } of lights.incident(p)) {
    const nn = s.twoSided && dot(n, l) <= 0 ? scale(n, -1) : n;
    const nl = dot(nn, l);
    if (nl <= 0) continue;
    const r = sub(scale(nn, 2 * nl), l);
    const highlight = s.specularModel === 'phong' ? Math.max(dot(e, r), 0) : Math.max(dot(nn, normalize(add(l, e))), 0);
    diffuse = add(diffuse, scale(radiance, nl));
    specular = add(specular, scale(radiance, Math.pow(highlight, s.shininess)));
  }
  const reflected = add(mul(s.ambient, lights.ambient(n)), mul(s.diffuse, diffuse));
  return add(add(s.emissive, mul(s.specular, specular)), mul(tint, reflected));
}
