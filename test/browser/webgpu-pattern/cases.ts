// The inputs each TSL function is tried on: ranges that cover what the materials feed it
// (magnified to strongly minified footprints, every duty, blur and radius), drawn from a seeded
// generator so a failing case can be replayed. Values are the per-type argument lists.
import { Matrix4, Mesh, PerspectiveCamera, PlaneGeometry } from 'three';
import { discSegment } from '../../../src/reference/aa/discBox';
import type { Signature } from './signatures';

export type Rand = () => number;
export type Arg = number | number[];

const u = (r: Rand, a: number, b: number) => a + (b - a) * r();
const logu = (r: Rand, a: number, b: number) => a * Math.pow(b / a, r());
const signed = (r: Rand, x: number) => (r() < 0.5 ? -x : x);
const dir = (r: Rand, len: number): number[] => {
  const t = u(r, 0, 2 * Math.PI);
  return [len * Math.cos(t), len * Math.sin(t)];
};
const uv = (r: Rand) => [u(r, 0, 1), u(r, 0, 1)];
// A screen derivative of uv: from 1e-4 (magnified ~100×) to 0.05 (minified) per pixel.
const duv = (r: Rand) => dir(r, logu(r, 1e-4, 0.05));

/** The generator of each function's arguments (in its signature's order). */
export const GENERATORS: Record<string, (r: Rand) => Arg[]> = {
  slPulse: (r) => [u(r, -20, 20), u(r, 0, 1)],
  slPulseCentre: (r) => [u(r, -20, 20), u(r, 0, 1)],
  slPulseSmooth: (r) => [u(r, -20, 20), u(r, 0, 1), u(r, 0, 0.5)],
  slFwidthEdge: (r) => [signed(r, logu(r, 1e-3, 2)), signed(r, logu(r, 1e-3, 2))],
  slTrapezoidCdf: (r) => {
    const h = logu(r, 1e-3, 1);
    return [u(r, -2, 2), h, h * r()];
  },
  slPulseIntegral1: (r) => [u(r, -50, 50), u(r, 0, 1)],
  slPulseIntegral2: (r) => [u(r, -50, 50), u(r, 0, 1)],
  slPulseBox: (r) => [u(r, -20, 20), signed(r, logu(r, 1e-3, 10)), signed(r, logu(r, 1e-3, 10)), u(r, 0, 1)],
  slPulseBoxHalfWidth: (r) => [u(r, -20, 20), logu(r, 1e-4, 5), u(r, 0, 1)],
  slAsinPositive: (r) => [r()],
  slDiscSegment: (r) => [u(r, 0, 0.6), u(r, 0.01, 0.5)],
  slDiscQuadrant: (r) => {
    const rad = u(r, 0.01, 0.5), X = u(r, -0.6, 0.6), Y = u(r, -0.6, 0.6);
    return [X, Y, discSegment(Math.abs(X), rad), discSegment(Math.abs(Y), rad), rad];
  },
  slDiscBox: (r) => {
    const p0 = [u(r, -3, 3), u(r, -3, 3)];
    return [p0, [p0[0] + logu(r, 0.05, 3), p0[1] + logu(r, 0.05, 3)], u(r, 0.05, 0.5)];
  },
  slSupersampleOffset: (r) => {
    const n = 1 + Math.floor(8 * r());
    return [[u(r, -1, 1), u(r, -1, 1)], [u(r, -1, 1), u(r, -1, 1)], Math.floor(n * r()), Math.floor(n * r()), n];
  },
  slPlaneUv: (r) => [[u(r, 0, 200), u(r, 0, 150)], [200, 150], 0, [4, 3]],
  slColorError: (r) => [[r(), r(), r()], [r(), r(), r()]],
  slCheckerCombine: (r) => [r(), r()],
  slGridCombine: (r) => [r(), r()],
  slDiscSmooth: (r) => [u(r, 0, 0.8), u(r, 0, 0.5), u(r, 0, 0.3)],
  slRingsCoord: (r) => [uv(r), u(r, 1, 60)],
  slRadialDirection: (r) => [r() < 0.05 ? [0, 0] : [u(r, -1, 1), u(r, -1, 1)]],
  slMipLevelFromGradients: (r) => [dir(r, logu(r, 1e-4, 1)), dir(r, logu(r, 1e-4, 1)), [2 ** Math.floor(11 * r()), 2 ** Math.floor(11 * r())]],
  slLevelColor: (r) => [u(r, -2, 13)],
  slDisplaceByHeight: (r) => [[u(r, -2, 2), u(r, -2, 2), u(r, -2, 2)], [u(r, -1, 1), u(r, -1, 1), u(r, -1, 1)], u(r, -1, 1), u(r, -2, 2)],
};
for (const name of ['Stripes', 'Checker', 'Grid', 'Dots', 'Rings']) {
  GENERATORS[`sl${name}`] = (r) => [uv(r), u(r, 1, 50), u(r, 0.05, 0.95)];
  GENERATORS[`sl${name}Blur`] = (r) => [uv(r), u(r, 1, 50), u(r, 0.05, 0.95), u(r, 0, 0.5)];
  GENERATORS[`sl${name}Fwidth`] = (r) => [uv(r), duv(r), duv(r), u(r, 1, 50), u(r, 0.05, 0.95)];
  GENERATORS[`sl${name}Box`] = (r) => [uv(r), duv(r), duv(r), logu(r, 1, 300), u(r, 0.05, 0.95)];
}

/** slPlaneUv's one matrix: inverse(P·V·M) of a plane 4×3 seen from above at a slant, as the pattern tests view it. */
export function planeClipToObject(): number[] {
  const camera = new PerspectiveCamera(50, 200 / 150, 0.1, 100);
  camera.position.set(0.3, 1, 2);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  const mesh = new Mesh(new PlaneGeometry(4, 3));
  mesh.rotation.x = -Math.PI / 2;
  mesh.updateMatrixWorld();
  const m = new Matrix4().multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse).multiply(mesh.matrixWorld);
  return m.invert().toArray();
}

/** Float32 values, every case's scalars in signature order (ints as floats, no mat4). */
export function packInputs(sig: Signature, cases: Arg[][]): Float32Array {
  const out: number[] = [];
  for (const c of cases) sig.inputs.forEach((t, i) => (t === 'mat4' ? undefined : out.push(...[c[i]].flat())));
  return new Float32Array(out);
}

/** The case with every scalar rounded to float32, as the GPU receives it. */
export const toFloat32 = (c: Arg[]): Arg[] => c.map((a) => (Array.isArray(a) ? a.map(Math.fround) : Math.fround(a)));
