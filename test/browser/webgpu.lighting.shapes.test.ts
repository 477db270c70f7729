// The TSL slCutoffWindow and slPhongShapedLight against their TypeScript twins (cutoffWindow,
// phongShapedLight), on WebGPURenderer's WebGL2 backend (forceWebGL) and native WebGPU: every
// shape (directional / point / spot × decay 0, 1, 2, other × cut-off or not), 512 random lights
// of that shape each, and the generated shader holding only the terms its shape keeps.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { assertWebGPU, type HarnessPage } from './harness/page';
import { BACKENDS, openWebGPUHarness } from './webgpu/kit/harness';
import { mulberry32 } from '../shared/random';
import { cutoffWindow } from '../../src/reference/lighting/distanceAttenuation';
import { lightShape, phongShapedLight } from '../../src/reference/lighting/lightShape';
import type { LightSums, PhongOptions } from '../../src/reference/lighting/phongModel';
import type { PackedLight } from '../../src/reference/lighting/sceneLights';
import type { Vec3 } from '../../src/reference/vec3';
import { slPhongShapedLight } from '../../src/tsl/lighting';

type Rand = () => number;
type V4 = [number, number, number, number];
interface Case {
  slots: V4[];
  expected: number[];
}

let h: HarnessPage;
beforeAll(async () => {
  h = await openWebGPUHarness();
  await assertWebGPU(h.page);
});
afterAll(async () => h?.close());

const COUNT = 512;
// the tolerances of the other TSL tests (webgpu.lighting.tsl.test.ts): float32 on the GPU against
// float64 in the twin, |gpu − twin| ≤ ABS + REL·|twin|
const ABS = 2e-5;
const REL = 5e-5;

const f = Math.fround;
const range = (r: Rand, lo: number, hi: number) => f(lo + (hi - lo) * r());
function unit(r: Rand): Vec3 {
  for (;;) {
    const v = [r() * 2 - 1, r() * 2 - 1, r() * 2 - 1];
    const len = Math.hypot(v[0], v[1], v[2]);
    if (len > 0.1 && len <= 1) return [f(v[0] / len), f(v[1] / len), f(v[2] / len)];
  }
}
const v4 = (v: readonly number[], w = 0): V4 => [v[0], v[1], v[2], v.length > 3 ? v[3] : w];
const color = (r: Rand): Vec3 => [range(r, 0, 2), range(r, 0, 2), range(r, 0, 2)];

/** A light of `shape` and a point p it lights from 0.05 to 6 away (under 0.1 the 100 caps of decays 1 and 2 bite). */
function shapedLight(r: Rand, shape: number): { L: PackedLight; p: Vec3 } {
  const kind = shape & 3;
  const decayClass = (shape >> 2) & 3;
  const p: Vec3 = [range(r, -2, 2), range(r, -2, 2), range(r, -2, 2)];
  const c = color(r);
  // a directional light ignores its decay and cut-off bits: a cut-off in the data shows it
  if (kind === 0) return { L: { position: v4(unit(r), -1), colorCutoff: v4(c, shape & 16 ? range(r, 0.2, 1) : 0), spot: [0, 0, 0, 1] }, p };
  const dir = unit(r);
  const d = range(r, 0.05, 6);
  const position: Vec3 = [f(p[0] + dir[0] * d), f(p[1] + dir[1] * d), f(p[2] + dir[2] * d)];
  const invCutoff = shape & 16 ? f(1 / range(r, d * 0.8, d * 3)) : 0;
  const decay = decayClass < 3 ? decayClass : range(r, 0.05, 2.95);
  const colorCutoff = v4(c, invCutoff);
  if (kind === 1) return { L: { position: v4(position, decay), colorCutoff, spot: [0, 0, 0, 1] }, p };
  // spot.xyz is three's spot direction (from the cone's target to the light, as l is), near l, so
  // that the cone's edge is crossed
  const axis = unit(r).map((x, i) => dir[i] + 0.4 * x);
  const len = Math.hypot(...axis);
  const coneCos = range(r, 0.5, 0.95);
  const scale = f(1 / range(r, 0.01, 0.2));
  const spot: V4 = [f((axis[0] / len) * scale), f((axis[1] / len) * scale), f((axis[2] / len) * scale), f(-coneCos * scale)];
  return { L: { position: v4(position, decay), colorCutoff, spot }, p };
}

const blinn: PhongOptions = { specularModel: 'blinn', twoSided: false };
const sums0 = (): LightSums => ({ ambient: [0, 0, 0], diffuse: [0, 0, 0], specular: [0, 0, 0] });
function shapedCase(r: Rand, shape: number, part: 'diffuse' | 'specular'): Case {
  const { L, p } = shapedLight(r, shape);
  // the generator makes lights of the shape asked for (a directional light's is always 0)
  expect(lightShape(L)).toBe(shape & 3 ? shape : 0);
  for (;;) {
    const n = unit(r);
    const e = unit(r);
    const toLight = shape & 3 ? [L.position[0] - p[0], L.position[1] - p[1], L.position[2] - p[2]] : L.position;
    const nl = (n[0] * toLight[0] + n[1] * toLight[1] + n[2] * toLight[2]) / Math.hypot(toLight[0], toLight[1], toLight[2]);
    // n·l away from 0, where the GPU's rounding may flip the step that turns a light from behind off
    if (Math.abs(nl) < 1e-3) continue;
    const shininess = range(r, 1, 100);
    const expected = [...phongShapedLight(sums0(), shape, L, p, n, e, shininess, blinn)[part]];
    return { slots: [v4(L.position), v4(L.colorCutoff), v4(L.spot), v4(p), v4(n), v4(e), [shininess, 0, 0, 0]], expected };
  }
}

const SHAPES = Array.from({ length: 32 }, (_, s) => s).filter((s) => (s & 3) !== 3);
const KIND = ['directional', 'point', 'spot'];
const label = (s: number) => `${s} (${KIND[s & 3]}, decay ${['0', '1', '2', 'other'][(s >> 2) & 3]}${s & 16 ? ', cut-off' : ''})`;

async function compare(backend: string, name: string, cases: Case[], shader = false) {
  const slots = cases[0].slots.map((_, k) => cases.flatMap((c) => c.slots[k]));
  const result = await h.call<{ values: number[]; webgpu: boolean; fragmentShader?: string }>('evalTslLighting', { backend, name, count: cases.length, slots, shader });
  expect(result.webgpu, 'the backend three used').toBe(backend === 'webgpu');
  let worst = 0;
  let spread = 0;
  let failures = 0;
  cases.forEach((c, i) =>
    c.expected.forEach((want, ch) => {
      const err = Math.abs(result.values[i * 4 + ch] - want);
      worst = Math.max(worst, err / Math.max(1, Math.abs(want)));
      spread = Math.max(spread, Math.abs(want - cases[0].expected[ch]));
      if (!(err <= ABS + REL * Math.abs(want))) failures++;
    }),
  );
  console.log('FIGURE', backend, name, 'worst relative error', worst.toExponential(2));
  expect(spread, 'the twin’s values are not all the same').toBeGreaterThan(1e-3);
  expect(failures, `cases off their twin (worst relative error ${worst.toExponential(2)})`).toBe(0);
  return result.fragmentShader ?? '';
}

describe.each(BACKENDS)('slCutoffWindow and slPhongShapedLight on WebGPURenderer (%s backend)', (backend) => {
  it('slCutoffWindow matches its twin (r from 0, no cut-off, past 1, where it is 0)', async () => {
    const rand = mulberry32(0xc0ff);
    const cases = Array.from({ length: COUNT }, (): Case => {
      const r = rand() < 0.1 ? 0 : range(rand, 0, 1.3);
      return { slots: [[r, 0, 0, 0]], expected: [cutoffWindow(r)] };
    });
    await compare(backend, 'slCutoffWindow', cases);
  });

  it.each(SHAPES.map((s) => [label(s), s] as const))('slPhongShapedLight, shape %s, matches its twin and keeps only its terms', async (_, shape) => {
    const rand = mulberry32(0x5a9e + shape * 7919);
    let fragment = '';
    for (const part of ['diffuse', 'specular'] as const) {
      const cases = Array.from({ length: COUNT }, () => shapedCase(rand, shape, part));
      const code = await compare(backend, `slPhongShapedLight:${shape}.${part}`, cases, part === 'diffuse');
      if (part === 'diffuse') fragment = code;
    }
    const has = (fn: string) => new RegExp(`\\b${fn}\\b`).test(fragment);
    expect(has('slBlinnSpecular'), 'the shader holds the library’s named functions').toBe(true);
    const kind = shape & 3;
    expect(has('slSpotAttenuation'), 'a cone term').toBe(kind === 2);
    const other = kind !== 0 && ((shape >> 2) & 3) === 3;
    expect(has('slDistanceAttenuation'), 'a pow() falloff').toBe(other);
    // another decay calls slDistanceAttenuation with no cut-off (a window of exactly 1), as the GLSL does
    expect(has('slCutoffWindow'), 'a cut-off window').toBe(other || (kind !== 0 && (shape & 16) !== 0));
  });
});

describe('slPhongShapedLight’s shape argument', () => {
  it.each([3, 7, 32, -1, 1.5, Number.NaN])('rejects shape %s, naming it and what is allowed', (shape) => {
    const call = () => slPhongShapedLight({} as never, shape, {} as never, {} as never, {} as never, 1, {} as never, {} as never, {} as never, 1, blinn);
    expect(call).toThrow(new RegExp(`shape ${String(shape).replace('.', '\\.')} is not a light shape; allowed: an integer 0–31`));
  });
});
