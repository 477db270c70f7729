// TSL sibling of src/glsl/pattern/radialDirection.glsl; twin: radialDirection in src/reference/pattern/radialDirection.ts.
import { Fn, length, max, mix, step, vec2 } from 'three/tsl';
import { fnLayout, type V2 } from '../aa/fnLayout';

/** slRadialDirection: q normalised, or (1, 0) at q = 0 (no branch). */
export const slRadialDirection = /* @__PURE__ */ Fn(([q]: [V2]) => {
  const d = length(q).toVar();
  return mix(vec2(1, 0), q.div(max(d, 1e-12)), step(1e-12, d));
}).setLayout(fnLayout('slRadialDirection', 'vec2', { q: 'vec2' }));
