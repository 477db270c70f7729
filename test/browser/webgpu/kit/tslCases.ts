// Random inputs for the TSL lighting functions and what their TypeScript twins (src/reference)
// say for them. Inputs are rounded to float32 first, as the GPU receives them.
import { blinnSpecular } from '../../../../src/reference/lighting/blinnSpecular';
import { diffuseBrdf, specularBrdf } from '../../../../src/reference/lighting/brdf';
import { distanceAttenuation } from '../../../../src/reference/lighting/distanceAttenuation';
import { eyeVectorView, eyeVectorWorld } from '../../../../src/reference/lighting/eyeVector';
import { hemisphereAmbient } from '../../../../src/reference/lighting/hemisphereAmbient';
import { lambert } from '../../../../src/reference/lighting/lambert';
import { probeIrradiance } from '../../../../src/reference/lighting/probeIrradiance';
import { phongLight, specularTerm, type LightSums, type PhongOptions } from '../../../../src/reference/lighting/phongModel';
import { phongSpecular } from '../../../../src/reference/lighting/phongSpecular';
import { phongLightSlot, phongPackedLight, phongSceneLights, PACKED_LIGHT_FLOATS, type PackedLight } from '../../../../src/reference/lighting/sceneLights';
import { clusterIndex, sliceScaleBias } from '../../../../src/reference/lighting/clusterIndex';
import { spotAttenuation } from '../../../../src/reference/lighting/spotAttenuation';
import { dot, type Vec3 } from '../../../../src/reference/vec3';
import { sRGBTransferOETF } from '../../../../src/reference/output';

type Rand = () => number;
type V4 = [number, number, number, number];
/** One case: its input slots (4 floats each) and the twin's output (1 or 3 numbers). */
export interface TslCase {
  slots: V4[];
  expected: number[];
  /** Its lights in the light texture's layout (LIGHTS_PER_CASE × 16 floats): the page puts case i's from light i·LIGHTS_PER_CASE on. */
  data?: number[];
}
/** Lights a case with `data` has in the light texture (512 cases: 1536 lights, 6 rows of 256). */
export const LIGHTS_PER_CASE = 3;

const f = Math.fround;
const range = (r: Rand, lo: number, hi: number) => f(lo + (hi - lo) * r());
function unit(r: Rand): Vec3 {
  for (;;) {
    const v = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    const len = Math.hypot(v[0], v[1], v[2]);
    if (len > 0.1 && len <= 1) return [f(v[0] / len), f(v[1] / len), f(v[2] / len)];
  }
}
const color = (r: Rand): Vec3 => [range(r, 0, 2), range(r, 0, 2), range(r, 0, 2)];
const v4 = (v: readonly number[], w = 0): V4 => [v[0], v[1], v[2], v.length > 3 ? v[3] : w];
const s = (x: number): V4 => [x, 0, 0, 0];

/**
 * n, l, e with n·l away from 0 (within 1e-3 the GPU's rounding may flip the step that turns a
 * light from behind off; the twin's step is exact), and a shininess in [1, 100].
 */
function nle(r: Rand) {
  for (;;) {
    const n = unit(r);
    const l = unit(r);
    if (Math.abs(dot(n, l)) > 1e-3) return { n, l, e: unit(r), p: range(r, 1, 100) };
  }
}

const specular = (twin: (n: Vec3, l: Vec3, e: Vec3, p: number) => number) => (r: Rand): TslCase => {
  const { n, l, e, p } = nle(r);
  return { slots: [v4(n), v4(l), v4(e), s(p)], expected: [twin(n, l, e, p)] };
};

const sums0 = (): LightSums => ({ ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] });
const phongLightCase = (o: PhongOptions, part: 'diffuse' | 'specular') => (r: Rand): TslCase => {
  const { n, l, e, p } = nle(r);
  const cl = color(r);
  return { slots: [v4(n), v4(l), v4(e), v4(cl), s(p)], expected: [...phongLight(sums0(), n, l, e, cl, p, o)[part]] };
};

/** A directional, point or spot light in the packed form, and a point p (given, or random) it lights from 0.2 to 6 away. */
function packedLight(r: Rand, at?: Vec3): { L: PackedLight; p: Vec3 } {
  const kind = Math.floor(r() * 3);
  const p: Vec3 = at ?? [range(r, -2, 2), range(r, -2, 2), range(r, -2, 2)];
  const c = color(r);
  if (kind === 0) return { L: { position: v4(unit(r), -1), colorCutoff: v4(c, 0), spot: [0, 0, 0, 1] }, p };
  const dir = unit(r);
  const d = range(r, 0.2, 6);
  const position: Vec3 = [f(p[0] + dir[0] * d), f(p[1] + dir[1] * d), f(p[2] + dir[2] * d)];
  const invCutoff = r() < 0.5 ? 0 : f(1 / range(r, d * 0.8, d * 3));
  const decay = range(r, 0, 2.5);
  if (kind === 1) return { L: { position: v4(position, decay), colorCutoff: v4(c, invCutoff), spot: [0, 0, 0, 1] }, p };
  // the axis near the direction from the point to the light (a spot's axis points from its
  // target back to it, as dot(l, axis) reads it), so that the cone's edge is crossed
  const axis = unit(r).map((x, i) => dir[i] + 0.4 * x);
  const len = Math.hypot(...axis);
  const coneCos = range(r, 0.5, 0.95);
  const scale = f(1 / range(r, 0.01, 0.2));
  return { L: { position: v4(position, decay), colorCutoff: v4(c, invCutoff), spot: [f((axis[0] / len) * scale), f((axis[1] / len) * scale), f((axis[2] / len) * scale), f(-coneCos * scale)] }, p };
}
const packedCase = (o: PhongOptions, part: 'diffuse' | 'specular') => (r: Rand): TslCase => {
  const { L, p } = packedLight(r);
  const { n, e, p: shininess } = nle(r);
  return { slots: [v4(L.position), v4(L.colorCutoff), v4(L.spot), v4(p), v4(n), v4(e), s(shininess)], expected: [...phongPackedLight(sums0(), L, p, n, e, shininess, o)[part]] };
};

/** LIGHTS_PER_CASE lights around one point, as texels (shadow slot 0), and the point. */
function lightTexels(r: Rand): { lights: PackedLight[]; texels: number[]; p: Vec3 } {
  const first = packedLight(r);
  const lights = [first.L, ...Array.from({ length: LIGHTS_PER_CASE - 1 }, () => packedLight(r, first.p).L)];
  const texels = lights.flatMap((L) => [...L.position, ...L.colorCutoff, ...L.spot, 0, 0, 0, 0]);
  if (texels.length !== LIGHTS_PER_CASE * PACKED_LIGHT_FLOATS) throw new Error('lightTexels: layout');
  return { lights, texels, p: first.p };
}
const slotCase = (o: PhongOptions, part: 'diffuse' | 'specular') => (r: Rand): TslCase => {
  const { texels, p } = lightTexels(r);
  const i = Math.floor(r() * LIGHTS_PER_CASE);
  const { n, e, p: shininess } = nle(r);
  return { slots: [s(i), v4(p), v4(n), v4(e), s(shininess)], expected: [...phongLightSlot(sums0(), texels, i, p, n, e, shininess, o)[part]], data: texels };
};
// a surface that passes one of the sums through phongTerms: its ambient, diffuse or specular colour 1, the rest 0
const sceneCase = (o: PhongOptions, part: 'ambient' | 'diffuse' | 'specular') => (r: Rand): TslCase => {
  const { lights, texels, p } = lightTexels(r);
  const count = Math.floor(r() * (LIGHTS_PER_CASE + 1));
  const { n, e, p: shininess } = nle(r);
  const base = color(r);
  const g = Array.from({ length: 9 }, () => range(r, -1, 1));
  const one = (k: typeof part): Vec3 => (k === part ? [1, 1, 1] : [0, 0, 0]);
  const terms = phongSceneLights({ emissive: [0, 0, 0], ambient: one('ambient'), diffuse: one('diffuse'), specular: one('specular'), shininess }, { ambient: base, hemisphereGradient: g, lights: lights.slice(0, count) }, p, n, e, o);
  const slots = [s(count), v4(base), v4(g.slice(0, 3)), v4(g.slice(3, 6)), v4(g.slice(6, 9)), v4(p), v4(n), v4(e), s(shininess)];
  return { slots, expected: [...(part === 'specular' ? terms.add : terms.scaled)], data: texels };
};

/** A perspective (OpenGL depth) or orthographic projection, column-major, in float32. */
function projection(r: Rand, orthographic: boolean): { m: number[]; near: number; far: number } {
  const near = range(r, 0.05, 1);
  const far = f(near * range(r, 10, 1000));
  const aspect = range(r, 0.5, 2);
  if (orthographic) {
    const h = range(r, 1, 10);
    const w = h * aspect;
    return { m: [1 / w, 0, 0, 0, 0, 1 / h, 0, 0, 0, 0, -2 / (far - near), 0, 0, 0, -(far + near) / (far - near), 1].map(f), near, far };
  }
  const t = 1 / Math.tan(range(r, 0.3, 1.5) / 2);
  return { m: [t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far + near) / (near - far), -1, 0, 0, (2 * far * near) / (near - far), 0].map(f), near, far };
}
/**
 * A view-space point (a few beside or beyond the frustum, to be clamped) and its cluster, away
 * from every cell's edge: the twin gives the same cluster for the point moved by 1e-4 of itself
 * along each axis (there float32 and float64 may round to different cells).
 */
const clusterCase = (orthographic: boolean) => (r: Rand): TslCase => {
  for (;;) {
    const { m, near, far } = projection(r, orthographic);
    const grid = [32, 18, 24, orthographic ? 1 : 0] as const;
    const ssb = sliceScaleBias(near, far, grid[2], orthographic).map(f) as [number, number];
    const depth = f(near * Math.pow((far * 1.2) / (near * 0.5), r()) * 0.5);
    const half = orthographic ? 1 / m[0] : depth / m[0];
    const v: Vec3 = [f((r() * 2 - 1) * 1.3 * half), f((r() * 2 - 1) * 1.3 * half * (m[0] / m[5])), -depth];
    const want = clusterIndex(v, m, grid, ssb);
    const moved = [0, 1, 2].flatMap((axis) => [1 + 1e-4, 1 - 1e-4].map((k) => clusterIndex(v.map((c, j) => (j === axis ? c * k : c)) as unknown as Vec3, m, grid, ssb)));
    if (moved.some((c) => c.some((x, j) => x !== want[j]))) continue;
    return { slots: [v4(v), v4(m.slice(0, 4)), v4(m.slice(4, 8)), v4(m.slice(8, 12)), v4(m.slice(12, 16)), v4(grid), v4([...ssb, 0, 0])], expected: want };
  }
};

const blinn: PhongOptions = { specularModel: 'blinn', twoSided: false };
const phong: PhongOptions = { specularModel: 'phong', twoSided: false };
const phongTwoSided: PhongOptions = { specularModel: 'phong', twoSided: true };

/** Case generators by the page's case name (test/browser/webgpu/scenes/tslLighting.ts). */
export const TSL_CASES: Record<string, (r: Rand) => TslCase> = {
  // linear values around the curve's range, negatives and past 1 included
  slSRGBTransferOETF: (r) => {
    const c: V4 = [range(r, -0.05, 1.3), range(r, 0, 0.01), range(r, 0, 1), range(r, 0, 1)];
    return { slots: [c], expected: [sRGBTransferOETF(c[0]), sRGBTransferOETF(c[1]), sRGBTransferOETF(c[2])] };
  },
  slLambert: (r) => {
    const { n, l } = nle(r);
    return { slots: [v4(n), v4(l)], expected: [lambert(n, l)] };
  },
  slPhongSpecular: specular(phongSpecular),
  slBlinnSpecular: specular(blinnSpecular),
  'slSpecularTerm:phong': specular((n, l, e, p) => specularTerm(n, l, e, p, 'phong')),
  'slSpecularTerm:blinn': specular((n, l, e, p) => specularTerm(n, l, e, p, 'blinn')),
  slDistanceAttenuation: (r) => {
    const d = range(r, 0.05, 10);
    const invCutoff = r() < 0.3 ? 0 : f(1 / range(r, d * 0.5, d * 3));
    const decay = range(r, 0, 3);
    return { slots: [s(d), s(invCutoff), s(decay)], expected: [distanceAttenuation(d, invCutoff, decay)] };
  },
  slSpotAttenuation: (r) => {
    const angleCos = range(r, -1, 1);
    const scale = range(r, 0, 20);
    const offset = f(-range(r, -1, 1) * scale);
    return { slots: [s(angleCos), s(scale), s(offset)], expected: [spotAttenuation(angleCos, scale, offset)] };
  },
  slHemisphereAmbient: (r) => {
    const n = unit(r);
    const base = color(r);
    const g = Array.from({ length: 9 }, () => range(r, -1, 1));
    return { slots: [v4(n), v4(base), v4(g.slice(0, 3)), v4(g.slice(3, 6)), v4(g.slice(6, 9))], expected: [...hemisphereAmbient(n, base, g)] };
  },
  slProbeIrradiance: (r) => {
    const n = unit(r);
    const q = Array.from({ length: 6 }, (): Vec3 => [range(r, -1, 1), range(r, -1, 1), range(r, -1, 1)]);
    return { slots: [v4(n), ...q.map((c) => v4(c))], expected: [...probeIrradiance(n, q)] };
  },
  'slEyeVectorView:perspective': (r) => {
    const p: Vec3 = [range(r, -5, 5), range(r, -5, 5), range(r, -5, -0.5)];
    return { slots: [v4(p)], expected: [...eyeVectorView(p, false)] };
  },
  'slEyeVectorWorld:perspective': (r) => {
    const p: Vec3 = [range(r, -5, 5), range(r, -5, 5), range(r, -5, 5)];
    const cam: Vec3 = [range(r, -5, 5), range(r, -5, 5), range(r, 6, 9)];
    return { slots: [v4(p), v4(cam)], expected: [...eyeVectorWorld(p, cam, [0, 0, 1], false)] };
  },
  'slDiffuseBrdf:three': (r) => {
    const c = color(r);
    return { slots: [v4(c)], expected: [...diffuseBrdf(c, 'three')] };
  },
  'slSpecularBrdf:classic': (r) => {
    const sum = color(r);
    const c = color(r);
    return { slots: [v4(sum), v4(c)], expected: [...specularBrdf(sum, c, 'classic')] };
  },
  'slPhongLight:blinn.diffuse': phongLightCase(blinn, 'diffuse'),
  'slPhongLight:blinn.specular': phongLightCase(blinn, 'specular'),
  'slPhongLight:phong.specular': phongLightCase(phong, 'specular'),
  'slPhongLight:phongTwoSided.diffuse': phongLightCase(phongTwoSided, 'diffuse'),
  'slPhongLight:phongTwoSided.specular': phongLightCase(phongTwoSided, 'specular'),
  'slPhongPackedLight:blinn.diffuse': packedCase(blinn, 'diffuse'),
  'slPhongPackedLight:blinn.specular': packedCase(blinn, 'specular'),
  'slPhongLightSlot:blinn.diffuse': slotCase(blinn, 'diffuse'),
  'slPhongLightSlot:phong.specular': slotCase(phong, 'specular'),
  'slPhongSceneLights:blinn.ambient': sceneCase(blinn, 'ambient'),
  'slPhongSceneLights:blinn.diffuse': sceneCase(blinn, 'diffuse'),
  'slPhongSceneLights:blinn.specular': sceneCase(blinn, 'specular'),
  'slClusterIndex:perspective': clusterCase(false),
  'slClusterIndex:orthographic': clusterCase(true),
};
