// TSL sibling of src/glsl/aa/colorError.glsl; twin: colorError in src/reference/aa/colorError.ts.
import { dot, Fn, sqrt } from 'three/tsl';
import { fnLayout, type V3 } from './fnLayout';

/** slColorError: the RMS over the three channels of a − b (linear RGB). */
export const slColorError = /* @__PURE__ */ Fn(([a, b]: [V3, V3]) => {
  const d = a.sub(b).toVar();
  return sqrt(dot(d, d).div(3));
}).setLayout(fnLayout('slColorError', 'float', { a: 'vec3', b: 'vec3' }));
