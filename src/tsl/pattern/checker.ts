// TSL siblings of src/glsl/pattern/checker*.glsl; twins in src/reference/pattern/checker.ts (w is not used).
import { dot, Fn, max, mix, sqrt, step, vec2 } from 'three/tsl';
import { fnLayout, type F, type V2 } from '../aa/fnLayout';
import { slPulse } from '../aa/pulse';
import { slPulseBoxHalfWidth } from '../aa/pulseBoxHalfWidth';
import { slPulseSmooth } from '../aa/pulseSmooth';
import { slFwidthEdge } from '../aa/fwidthEdge';
import { BLUR_INPUTS, FILTERED_INPUTS, POINT_INPUTS } from './signatures';

/** slCheckerCombine: colour 1 where the two axes' pulses agree (both or neither). */
export const slCheckerCombine = /* @__PURE__ */ Fn(([a, b]: [F, F]) => a.mul(b).add(a.oneMinus().mul(b.oneMinus()))).setLayout(
  fnLayout('slCheckerCombine', 'float', { a: 'float', b: 'float' }),
);

/** slChecker: color1 where floor(u·f) + floor(v·f) is even. */
export const slChecker = /* @__PURE__ */ Fn(([uv, f, _w]: [V2, F, F]) => {
  void _w;
  const x = uv.mul(f).mul(0.5).toVar();
  return slCheckerCombine(slPulse(x.x, 0.5), slPulse(x.y, 0.5));
}).setLayout(fnLayout('slChecker', 'float', POINT_INPUTS));

/** slCheckerBlur: each axis smoothed over ±blur squares. */
export const slCheckerBlur = /* @__PURE__ */ Fn(([uv, f, _w, blur]: [V2, F, F, F]) => {
  void _w;
  const x = uv.mul(f).mul(0.5).toVar();
  const e = blur.mul(0.5);
  return slCheckerCombine(slPulseSmooth(x.x, 0.5, e), slPulseSmooth(x.y, 0.5, e));
}).setLayout(fnLayout('slCheckerBlur', 'float', BLUR_INPUTS));

/** slCheckerFwidth: each axis's edges one pixel wide. */
export const slCheckerFwidth = /* @__PURE__ */ Fn(([uv, dx, dy, f, _w]: [V2, V2, V2, F, F]) => {
  void _w;
  const x = uv.mul(f).mul(0.5).toVar();
  const gx = dx.mul(f).mul(0.5).toVar(), gy = dy.mul(f).mul(0.5).toVar();
  return slCheckerCombine(slPulseSmooth(x.x, 0.5, slFwidthEdge(gx.x, gy.x)), slPulseSmooth(x.y, 0.5, slFwidthEdge(gx.y, gy.y)));
}).setLayout(fnLayout('slCheckerFwidth', 'float', FILTERED_INPUTS));

/**
 * slCheckerBox: the checker is not separable, so the footprint is cut into 4 slices along its
 * longer side, each a separable box of the same RMS half-width per axis (see checkerBox.glsl).
 */
export const slCheckerBox = /* @__PURE__ */ Fn(([uv, dx, dy, f, _w]: [V2, V2, V2, F, F]) => {
  void _w;
  const x = uv.mul(f).mul(0.5).toVar();
  const gx = dx.mul(f).mul(0.5).toVar(), gy = dy.mul(f).mul(0.5).toVar();
  const longY = step(dot(gx, gx), dot(gy, gy)).toVar();
  const along = mix(gx, gy, longY).mul(0.25).toVar();
  const across = mix(gy, gx, longY).toVar();
  const h = max(sqrt(across.mul(across).add(along.mul(along))).mul(0.5), vec2(1e-4)).toVar();
  // The GLSL's 4-slice loop, unrolled: the count is fixed.
  let sum: F | null = null;
  for (let k = 0; k < 4; k++) {
    const c = x.add(along.mul(k - 1.5)).toVar();
    const slice = slCheckerCombine(slPulseBoxHalfWidth(c.x, h.x, 0.5), slPulseBoxHalfWidth(c.y, h.y, 0.5));
    sum = sum ? sum.add(slice) : slice;
  }
  return (sum as F).mul(0.25);
}).setLayout(fnLayout('slCheckerBox', 'float', FILTERED_INPUTS));
