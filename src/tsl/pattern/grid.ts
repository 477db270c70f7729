// TSL siblings of src/glsl/pattern/grid*.glsl; twins in src/reference/pattern/grid.ts.
import { Fn } from 'three/tsl';
import { fnLayout, type F, type V2 } from '../aa/fnLayout';
import { slPulse } from '../aa/pulse';
import { slPulseBox } from '../aa/pulseBox';
import { slPulseSmooth } from '../aa/pulseSmooth';
import { slFwidthEdge } from '../aa/fwidthEdge';
import { BLUR_INPUTS, FILTERED_INPUTS, POINT_INPUTS } from './signatures';

/** slGridCombine: colour 1 on either axis's line. */
export const slGridCombine = /* @__PURE__ */ Fn(([a, b]: [F, F]) => a.oneMinus().mul(b.oneMinus()).oneMinus()).setLayout(
  fnLayout('slGridCombine', 'float', { a: 'float', b: 'float' }),
);

// Lines of width w centred on the integers of uv·f.
const lineCoord = (uv: V2, f: F, w: F) => uv.mul(f).add(w.mul(0.5)).toVar();

/** slGrid: lines of width w (in cells) every 1/f. */
export const slGrid = /* @__PURE__ */ Fn(([uv, f, w]: [V2, F, F]) => {
  const x = lineCoord(uv, f, w);
  return slGridCombine(slPulse(x.x, w), slPulse(x.y, w));
}).setLayout(fnLayout('slGrid', 'float', POINT_INPUTS));

export const slGridBlur = /* @__PURE__ */ Fn(([uv, f, w, blur]: [V2, F, F, F]) => {
  const x = lineCoord(uv, f, w);
  return slGridCombine(slPulseSmooth(x.x, w, blur), slPulseSmooth(x.y, w, blur));
}).setLayout(fnLayout('slGridBlur', 'float', BLUR_INPUTS));

export const slGridFwidth = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const x = lineCoord(uv, f, w);
  return slGridCombine(slPulseSmooth(x.x, w, slFwidthEdge(dx.x.mul(f), dy.x.mul(f))), slPulseSmooth(x.y, w, slFwidthEdge(dx.y.mul(f), dy.y.mul(f))));
}).setLayout(fnLayout('slGridFwidth', 'float', FILTERED_INPUTS));

/** slGridBox: the grid is separable in coverage (1 − (1−a)(1−b)), so each axis is box-filtered alone. */
export const slGridBox = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const x = lineCoord(uv, f, w);
  return slGridCombine(slPulseBox(x.x, dx.x.mul(f), dy.x.mul(f), w), slPulseBox(x.y, dx.y.mul(f), dy.y.mul(f), w));
}).setLayout(fnLayout('slGridBox', 'float', FILTERED_INPUTS));
