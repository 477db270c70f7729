// TSL sibling of src/glsl/aa/pulseBoxHalfWidth.glsl; twin: pulseBoxHalfWidth in src/reference/aa/pulseBoxHalfWidth.ts.
import { Fn, fract } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';
import { slPulseIntegral1 } from './pulseIntegral';

/** slPulseBoxHalfWidth: the pulse train averaged over [x - h, x + h] (h >= 1e-4), in a local coordinate. */
export const slPulseBoxHalfWidth = /* @__PURE__ */ Fn(([x, h, w]: [F, F, F]) => {
  const y = fract(x).toVar();
  return slPulseIntegral1(y.add(h), w).sub(slPulseIntegral1(y.sub(h), w)).div(h.mul(2));
}).setLayout(fnLayout('slPulseBoxHalfWidth', 'float', { x: 'float', h: 'float', w: 'float' }));
