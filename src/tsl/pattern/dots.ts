// TSL siblings of src/glsl/pattern/dots*.glsl and discSmooth.glsl; twins in src/reference/pattern/dots.ts.
import { abs, dot, fract, Fn, length, max, min, mix, smoothstep, sqrt, step } from 'three/tsl';
import { fnLayout, type F, type V2 } from '../aa/fnLayout';
import { slDiscBox } from '../aa/discBox';
import { slFwidthEdge } from '../aa/fwidthEdge';
import { slTrapezoidCdf } from '../aa/trapezoidCdf';
import { slRadialDirection } from './radialDirection';
import { BLUR_INPUTS, FILTERED_INPUTS, POINT_INPUTS } from './signatures';

/** slDiscSmooth: 1 inside radius r of distance d, edges smoothed over ±e. */
export const slDiscSmooth = /* @__PURE__ */ Fn(([d, r, e0]: [F, F, F]) => {
  const e = max(e0, 1e-6).toVar();
  return smoothstep(e.negate(), e, r.sub(d)).sub(smoothstep(e.negate(), e, r.negate().sub(d)));
}).setLayout(fnLayout('slDiscSmooth', 'float', { d: 'float', r: 'float', e: 'float' }));

/** slDots: a disc of diameter w (in cells) at the centre of every cell of uv·f. */
export const slDots = /* @__PURE__ */ Fn(([uv, f, w]: [V2, F, F]) => step(w.mul(0.5), length(fract(uv.mul(f)).sub(0.5))).oneMinus()).setLayout(
  fnLayout('slDots', 'float', POINT_INPUTS),
);

export const slDotsBlur = /* @__PURE__ */ Fn(([uv, f, w, blur]: [V2, F, F, F]) => slDiscSmooth(length(fract(uv.mul(f)).sub(0.5)), w.mul(0.5), blur)).setLayout(
  fnLayout('slDotsBlur', 'float', BLUR_INPUTS),
);

/** slDotsFwidth: the disc's edge one pixel wide across the radius. */
export const slDotsFwidth = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const q = fract(uv.mul(f)).sub(0.5).toVar();
  const n = slRadialDirection(q).toVar();
  return slDiscSmooth(length(q), w.mul(0.5), slFwidthEdge(dot(n, dx).mul(f), dot(n, dy).mul(f)));
}).setLayout(fnLayout('slDotsFwidth', 'float', FILTERED_INPUTS));

/**
 * slDotsBox: the footprint's average: the straight-edge closed form for a footprint tiny against
 * the disc, else slDiscBox over the box of the footprint's per-axis variance.
 */
export const slDotsBox = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const r = w.mul(0.5).toVar();
  const p = uv.mul(f).toVar();
  const gx = dx.mul(f).toVar(), gy = dy.mul(f).toVar();
  const q = fract(p).sub(0.5).toVar();
  const n = slRadialDirection(q).toVar();
  const a = abs(dot(n, gx)).toVar(), b = abs(dot(n, gy)).toVar();
  const edge = slTrapezoidCdf(r.sub(length(q)), max(a, b).mul(0.5), min(a, b).mul(0.5));
  const hsz = sqrt(gx.mul(gx).add(gy.mul(gy))).mul(0.5).toVar();
  const c = fract(p).toVar();
  const area = slDiscBox(c.sub(hsz), c.add(hsz), r);
  const tiny = step(hsz.x.mul(hsz.y).mul(4), r.mul(r).div(1024));
  return mix(area, edge, tiny);
}).setLayout(fnLayout('slDotsBox', 'float', FILTERED_INPUTS));
