import { Matrix3, Vector3, type Color, type Light, type LightProbe } from 'three';

/**
 * three's LightProbes, summed (coefficients × intensity, as WebGLLights does), split by degree
 * in the lighting space: three's irradiance at the world normal w = M·n (shGetIrradianceAt) is
 *   c0·sh0 − 0.247708·sh6                                  a constant,
 * + 2·0.511664·(sh3·w_x + sh1·w_y + sh2·w_z)               linear in n through M,
 * + the band-2 terms, a quadratic form wᵀQw = nᵀ(MᵀQM)n.
 * The constant and linear parts join the ambient colour and the hemisphere gradient (free per
 * pixel); only the quadratic part is left to the shader (slProbeIrradiance: six coefficients of
 * x², y², z², xy, xz, yz). On a CPU rasteriser the whole SH per pixel cost as much as a light.
 */
export interface FoldedProbes {
  ambient: [number, number, number];
  /** Column-major 3×3, as Matrix3.elements: column j is the colour added per unit of n_j. */
  gradient: number[];
  /** The colours of x², y², z², xy, xz, yz. */
  quadratic: [number, number, number][];
}

const C0 = 0.886227;
const C1 = 2 * 0.511664;
const C2 = 0.429043;

/** The summed coefficients of the probes among `lights` (zero without any). */
export function probeCoefficients(lights: readonly Light[]): Vector3[] {
  const sh = Array.from({ length: 9 }, () => new Vector3());
  for (const l of lights as LightProbe[]) {
    if (!l.isLightProbe) continue;
    for (let j = 0; j < 9; j++) sh[j].addScaledVector(l.sh.coefficients[j], l.intensity);
  }
  return sh;
}

/** Folds the coefficients `sh` for the lighting space whose normals reach world space through `toWorld`. */
export function foldProbes(sh: readonly Vector3[], toWorld: Matrix3): FoldedProbes {
  const m = toWorld.elements; // column-major: m[c * 3 + r]
  const M = (r: number, c: number) => m[c * 3 + r];
  const ch = (v: Vector3, i: number) => (i === 0 ? v.x : i === 1 ? v.y : v.z);
  const ambient: [number, number, number] = [0, 1, 2].map((i) => C0 * ch(sh[0], i) - 0.247708 * ch(sh[6], i)) as [number, number, number];
  const gradient = new Array<number>(9).fill(0);
  const quadratic: [number, number, number][] = Array.from({ length: 6 }, () => [0, 0, 0]);
  for (let i = 0; i < 3; i++) {
    // linear part in world axes x, y, z, then through M
    const L = [C1 * ch(sh[3], i), C1 * ch(sh[1], i), C1 * ch(sh[2], i)];
    for (let j = 0; j < 3; j++) gradient[j * 3 + i] = L[0] * M(0, j) + L[1] * M(1, j) + L[2] * M(2, j);
    const q = [
      [C2 * ch(sh[8], i), C2 * ch(sh[4], i), C2 * ch(sh[7], i)],
      [C2 * ch(sh[4], i), -C2 * ch(sh[8], i), C2 * ch(sh[5], i)],
      [C2 * ch(sh[7], i), C2 * ch(sh[5], i), 0.743125 * ch(sh[6], i)],
    ];
    // Q' = Mᵀ Q M
    const Qp = (a: number, b: number) => {
      let s = 0;
      for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) s += M(r, a) * q[r][c] * M(c, b);
      return s;
    };
    const coeffs = [Qp(0, 0), Qp(1, 1), Qp(2, 2), 2 * Qp(0, 1), 2 * Qp(0, 2), 2 * Qp(1, 2)];
    coeffs.forEach((v, k) => (quadratic[k][i] = v));
  }
  return { ambient, gradient, quadratic };
}

/** Adds the folded probes to the light uniforms: ambient and gradient in place, the quadratic part set. */
export function applyFoldedProbes(f: FoldedProbes, ambient: Color, gradient: Matrix3, quadratic: Vector3[]): void {
  ambient.r += f.ambient[0];
  ambient.g += f.ambient[1];
  ambient.b += f.ambient[2];
  f.gradient.forEach((v, k) => (gradient.elements[k] += v));
  f.quadratic.forEach((q, k) => quadratic[k].set(q[0], q[1], q[2]));
}
