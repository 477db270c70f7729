// TSL siblings of src/glsl/aa/pulse.glsl and pulseCentre.glsl; twins in src/reference/aa/pulse.ts.
import { float, Fn, fract, step } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';

/** slPulse: 1 where fract(x) < w (color1), else 0 — the lecture's stripe test, unfiltered. */
export const slPulse = /* @__PURE__ */ Fn(([x, w]: [F, F]) => float(1).sub(step(w, fract(x)))).setLayout(
  fnLayout('slPulse', 'float', { x: 'float', w: 'float' }),
);

/** slPulseCentre: offset of x from the centre of its pulse, in [-0.5, 0.5); the pulse is |c| < w/2. */
export const slPulseCentre = /* @__PURE__ */ Fn(([x, w]: [F, F]) => fract(x.sub(w.mul(0.5)).add(0.5)).sub(0.5)).setLayout(
  fnLayout('slPulseCentre', 'float', { x: 'float', w: 'float' }),
);
