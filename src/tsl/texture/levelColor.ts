// TSL sibling of src/glsl/texture/levelColor.glsl; twin: levelColor (and LEVEL_COLORS) in src/reference/texture/levelColor.ts.
import { abs, clamp, Fn, max, vec3 } from 'three/tsl';
import { fnLayout, type F, type V3 } from '../aa/fnLayout';

// The legend, as the GLSL's SL_LEVEL_COLORS (linear RGB, multiples of 0.2: exact in RGBA8).
const LEVEL_COLORS: readonly (readonly [number, number, number])[] = [
  [1, 0.2, 0.2], [1, 0.6, 0], [1, 1, 0.2], [0.2, 0.8, 0.2],
  [0, 0.8, 0.8], [0.2, 0.4, 1], [0.6, 0.2, 1], [1, 0.2, 0.8],
  [1, 1, 1], [0.6, 0.6, 0.6], [0.2, 0.2, 0.2], [0.4, 0.2, 0],
];

/**
 * slLevelColor: one colour per mip level, blended between neighbours for a fractional level
 * (clamped to 0 … 11). Written as a sum of hat weights max(0, 1 − |l − k|) instead of an
 * indexed constant array: for l in [i, i+1] only k = i and i+1 weigh, by 1 − t and t, which
 * is the GLSL's mix exactly, and no array indexing differs between the backends.
 */
export const slLevelColor = /* @__PURE__ */ Fn(([level]: [F]) => {
  const l = clamp(level, 0, LEVEL_COLORS.length - 1).toVar();
  let sum: V3 | null = null;
  LEVEL_COLORS.forEach((c, k) => {
    const term = vec3(...c).mul(max(abs(l.sub(k)).oneMinus(), 0));
    sum = sum ? sum.add(term) : term;
  });
  return sum as unknown as V3;
}).setLayout(fnLayout('slLevelColor', 'vec3', { level: 'float' }));
