// TSL siblings of src/glsl/pattern/stripes*.glsl; twins in src/reference/pattern/stripes.ts.
import { Fn } from 'three/tsl';
import { fnLayout, type F, type V2 } from '../aa/fnLayout';
import { slPulse } from '../aa/pulse';
import { slPulseBox } from '../aa/pulseBox';
import { slPulseSmooth } from '../aa/pulseSmooth';
import { slFwidthEdge } from '../aa/fwidthEdge';
import { BLUR_INPUTS, FILTERED_INPUTS, POINT_INPUTS } from './signatures';

/** slStripes: the lecture's stripes, color1 where fract(u·f) < w. */
export const slStripes = /* @__PURE__ */ Fn(([uv, f, w]: [V2, F, F]) => slPulse(uv.x.mul(f), w)).setLayout(fnLayout('slStripes', 'float', POINT_INPUTS));

/** slStripesBlur: both edges smoothed over ±blur periods. */
export const slStripesBlur = /* @__PURE__ */ Fn(([uv, f, w, blur]: [V2, F, F, F]) => slPulseSmooth(uv.x.mul(f), w, blur)).setLayout(
  fnLayout('slStripesBlur', 'float', BLUR_INPUTS),
);

/** slStripesFwidth: edges one pixel wide, from the derivatives of u. */
export const slStripesFwidth = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) =>
  slPulseSmooth(uv.x.mul(f), w, slFwidthEdge(dx.x.mul(f), dy.x.mul(f))),
).setLayout(fnLayout('slStripesFwidth', 'float', FILTERED_INPUTS));

/** slStripesBox: the exact average over the pixel footprint (the mean w when strongly minified). */
export const slStripesBox = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => slPulseBox(uv.x.mul(f), dx.x.mul(f), dy.x.mul(f), w)).setLayout(
  fnLayout('slStripesBox', 'float', FILTERED_INPUTS),
);
