// TSL siblings of src/glsl/pattern/rings*.glsl; twins in src/reference/pattern/rings.ts.
import { dot, Fn, length } from 'three/tsl';
import { fnLayout, type F, type V2 } from '../aa/fnLayout';
import { slPulse } from '../aa/pulse';
import { slPulseBox } from '../aa/pulseBox';
import { slPulseSmooth } from '../aa/pulseSmooth';
import { slFwidthEdge } from '../aa/fwidthEdge';
import { slRadialDirection } from './radialDirection';
import { BLUR_INPUTS, FILTERED_INPUTS, POINT_INPUTS } from './signatures';

/** slRingsCoord: f times the distance from the centre of uv space. */
export const slRingsCoord = /* @__PURE__ */ Fn(([uv, f]: [V2, F]) => f.mul(length(uv.sub(0.5)))).setLayout(
  fnLayout('slRingsCoord', 'float', { uv: 'vec2', f: 'float' }),
);

/** slRings: concentric rings of width w (in periods) around uv (0.5, 0.5). */
export const slRings = /* @__PURE__ */ Fn(([uv, f, w]: [V2, F, F]) => slPulse(slRingsCoord(uv, f), w)).setLayout(fnLayout('slRings', 'float', POINT_INPUTS));

export const slRingsBlur = /* @__PURE__ */ Fn(([uv, f, w, blur]: [V2, F, F, F]) => slPulseSmooth(slRingsCoord(uv, f), w, blur)).setLayout(
  fnLayout('slRingsBlur', 'float', BLUR_INPUTS),
);

/** slRingsFwidth / slRingsBox: the radial coordinate's derivatives are those of uv along the radius. */
export const slRingsFwidth = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const n = slRadialDirection(uv.sub(0.5)).toVar();
  return slPulseSmooth(slRingsCoord(uv, f), w, slFwidthEdge(dot(n, dx).mul(f), dot(n, dy).mul(f)));
}).setLayout(fnLayout('slRingsFwidth', 'float', FILTERED_INPUTS));

export const slRingsBox = /* @__PURE__ */ Fn(([uv, dx, dy, f, w]: [V2, V2, V2, F, F]) => {
  const n = slRadialDirection(uv.sub(0.5)).toVar();
  return slPulseBox(slRingsCoord(uv, f), dot(n, dx).mul(f), dot(n, dy).mul(f), w);
}).setLayout(fnLayout('slRingsBox', 'float', FILTERED_INPUTS));
