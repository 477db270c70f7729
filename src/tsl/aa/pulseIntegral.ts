// TSL siblings of src/glsl/aa/pulseIntegral1.glsl and pulseIntegral2.glsl; twins in src/reference/aa/pulseIntegral.ts.
import { floor, Fn, fract, max, min } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';

/** slPulseIntegral1: first antiderivative of the pulse train, floor(x)·w + min(fract(x), w). */
export const slPulseIntegral1 = /* @__PURE__ */ Fn(([x, w]: [F, F]) => floor(x).mul(w).add(min(fract(x), w))).setLayout(
  fnLayout('slPulseIntegral1', 'float', { x: 'float', w: 'float' }),
);

/** slPulseIntegral2: second antiderivative; a second difference of it averages the pulse over a trapezoid. */
export const slPulseIntegral2 = /* @__PURE__ */ Fn(([x, w]: [F, F]) => {
  const n = floor(x).toVar();
  const f = x.sub(n).toVar();
  const m = min(f, w).toVar();
  return w.mul(n).mul(n.sub(1)).mul(0.5)
    .add(n.mul(w.sub(w.mul(w).mul(0.5))))
    .add(n.mul(w).mul(f))
    .add(m.mul(m).mul(0.5))
    .add(w.mul(max(f.sub(w), 0)));
}).setLayout(fnLayout('slPulseIntegral2', 'float', { x: 'float', w: 'float' }));
