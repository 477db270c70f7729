// The TSL functions of src/tsl/aa, src/tsl/pattern and src/tsl/texture against the same
// TypeScript twins as their GLSL siblings: each evaluated for a grid of seeded inputs, one case
// per pixel of a float target, on WebGPURenderer's WebGL2 backend (forceWebGL) and on native WebGPU.
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import * as aaTwins from '../../src/reference/aa/index';
import * as patternTwins from '../../src/reference/pattern/index';
import * as textureTwins from '../../src/reference/texture/index';
import { assertWebGPU, openHarness, type HarnessPage } from './harness/page';
import { mulberry32 } from '../shared/random';
import { GENERATORS, packInputs, planeClipToObject, toFloat32, type Arg } from './webgpu-pattern/cases';
import { SIGNATURES } from './webgpu-pattern/signatures';

const TWINS = { ...aaTwins, ...patternTwins, ...textureTwins } as unknown as Record<string, (...args: unknown[]) => number | readonly number[]>;
const twinOf = (fn: string) => TWINS[fn[2].toLowerCase() + fn.slice(3)];

/**
 * Allowed |GPU − twin| per function: absolute + relative × |twin|. Float32 on the GPU against
 * float64 here; the closed-form filters take second differences of large antiderivatives, so
 * they lose more (still far under 1/255 of coverage). Measured worst values are in the messages.
 */
// Measured on SwiftShader (both backends alike): slPulseBoxHalfWidth 2.9e-4 (a P1 difference over
// 2h, h down to 1e-4), slCheckerBox 2.6e-4 (its slices), slRingsBox 2.6e-4, slPlaneUv 3.0e-4 in uv
// (a projective inverse); every other function within the default.
const TOLERANCE: Record<string, [number, number]> = {
  slPulseBoxHalfWidth: [4e-4, 2e-6],
  slCheckerBox: [4e-4, 2e-6],
  slRingsBox: [4e-4, 2e-6],
  slPlaneUv: [4e-4, 2e-6],
};
// Coverage functions that are 0 or 1 (the unfiltered patterns): both values must appear.
const BINARY = new Set(['slPulse', 'slStripes', 'slChecker', 'slGrid', 'slDots', 'slRings']);
const DEFAULT_TOLERANCE: [number, number] = [2e-4, 2e-6];

const W = 64, H = 32;
const CLIP_TO_OBJECT = planeClipToObject();

let h: HarnessPage;
beforeAll(async () => {
  h = await openHarness('/test/browser/webgpu-pattern/index.html');
});
afterAll(async () => h?.close());

const decode = (s: string) => new Float32Array(Uint8Array.from(Buffer.from(s, 'base64')).buffer);
const components = (v: number | readonly number[]) => (typeof v === 'number' ? [v] : [...v]);

// The twin at the case and at cases nudged by ±1e-5 (relative, or absolute near 0) in one
// scalar or in all: where a case lies on a discontinuity (an edge of fract or step), float32
// rounding on the GPU may land on either side, and one of these is then the right comparison.
function nudged(fn: string, c: Arg[]): Arg[][] {
  const sig = SIGNATURES[fn];
  const out: Arg[][] = [];
  const d = (x: number, s: number) => x + s * 1e-5 * Math.max(Math.abs(x), 1);
  for (const s of [-1, 1]) {
    out.push(c.map((a, i) => (sig.inputs[i] === 'int' || sig.inputs[i] === 'mat4' ? a : Array.isArray(a) ? a.map((x) => d(x, s)) : d(a, s))));
    c.forEach((a, i) => {
      if (sig.inputs[i] === 'int' || sig.inputs[i] === 'mat4') return;
      const n = Array.isArray(a) ? a.length : 1;
      for (let k = 0; k < n; k++) {
        const copy = c.slice();
        copy[i] = Array.isArray(a) ? a.map((x, j) => (j === k ? d(x, s) : x)) : d(a as number, s);
        out.push(copy);
      }
    });
  }
  return out;
}

async function check(fn: string, backend: 'webgl' | 'webgpu') {
  const sig = SIGNATURES[fn];
  const twin = twinOf(fn);
  expect(twin, `twin of ${fn}`).toBeTypeOf('function');
  const rand = mulberry32(0x5eed + fn.length * 7919 + fn.charCodeAt(2) * 31 + fn.charCodeAt(fn.length - 1));
  const cases = Array.from({ length: W * H }, () => toFloat32(GENERATORS[fn](rand)));
  const inputs = Buffer.from(packInputs(sig, cases).buffer).toString('base64');
  const result = await h.call<{ base64: string; native: boolean }>('tslEvaluate', { backend, fn, width: W, height: H, inputs, matrix: CLIP_TO_OBJECT });
  expect(result.native, 'the backend asked for').toBe(backend === 'webgpu');
  const got = decode(result.base64);
  const [abs, rel] = TOLERANCE[fn] ?? DEFAULT_TOLERANCE;
  const withMatrix = (c: Arg[]) => c.map((a, i) => (sig.inputs[i] === 'mat4' ? CLIP_TO_OBJECT : a));
  const error = (c: Arg[], p: number) => {
    const want = components(twin(...withMatrix(c)));
    return Math.max(...want.map((x, k) => Math.abs(got[p * 4 + k] - x) / (abs + rel * Math.abs(x))));
  };
  let exactWithin = 0, worstExact = 0, worstNear = 0;
  const spread = new Set<number>();
  cases.forEach((c, p) => {
    const e = error(c, p);
    worstExact = Math.max(worstExact, e);
    if (e <= 1) exactWithin++;
    const near = e <= 1 ? e : Math.min(e, ...nudged(fn, c).map((n) => error(n, p)));
    worstNear = Math.max(worstNear, near);
    spread.add(Math.round(got[p * 4] * 1000));
  });
  // In units of the tolerance: 1 is the allowed error.
  expect(spread.size, 'the outputs are not all alike').toBeGreaterThanOrEqual(BINARY.has(fn) ? 2 : 20);
  expect(exactWithin / cases.length, `${fn} on ${backend}: fraction within tolerance at the exact inputs (worst ${worstExact.toPrecision(3)}× tolerance)`).toBeGreaterThanOrEqual(0.99);
  expect(worstNear, `${fn} on ${backend}: worst error, nudged across an edge where that is closer, × tolerance [${abs}, ${rel}]`).toBeLessThanOrEqual(1);
}

const NAMES = Object.keys(SIGNATURES);

describe('every TSL function matches its twin on WebGPURenderer (forceWebGL: WebGL2 backend)', () => {
  for (const fn of NAMES) it(fn, () => check(fn, 'webgl'));
});

describe('every TSL function matches its twin on the native WebGPU backend', () => {
  beforeAll(async () => assertWebGPU(h.page));
  for (const fn of NAMES) it(fn, () => check(fn, 'webgpu'));
});
