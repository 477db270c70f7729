// TSL sibling of src/glsl/aa/pulseBox.glsl; twin: pulseBox in src/reference/aa/pulseBox.ts.
import { abs, clamp, Fn, fract, max, min, mix, step } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';
import { slPulseCentre } from './pulse';
import { slPulseIntegral2 } from './pulseIntegral';
import { slTrapezoidCdf } from './trapezoidCdf';

/**
 * slPulseBox: the exact average of the pulse train (duty w) over the pixel footprint x +
 * dx·U(-½,½) + dy·U(-½,½). Under one period, the trapezoid CDF at the four edges that can
 * reach it; larger, a second difference of slPulseIntegral2 (see the GLSL file for why both).
 */
export const slPulseBox = /* @__PURE__ */ Fn(([x, dx, dy, w]: [F, F, F, F]) => {
  const h = max(max(abs(dx), abs(dy)).mul(0.5), 1e-7).toVar();
  const k = max(min(abs(dx), abs(dy)).mul(0.5), h.mul(0.01)).toVar();
  const c = slPulseCentre(x, w).toVar();
  const hw = w.mul(0.5).toVar();
  const T = (d: F) => slTrapezoidCdf(d, h, k);
  // 1 - T(d) = T(-d): the left neighbour's falling edge as a CDF of -d.
  const near = T(c.add(hw)).sub(T(c.sub(hw))).add(T(c.sub(hw).add(1).negate())).add(T(c.add(hw).sub(1)));
  const y = fract(x).toVar();
  const P = (t: F) => slPulseIntegral2(t, w);
  const far = P(y.add(h).add(k)).sub(P(y.add(h).sub(k))).sub(P(y.sub(h).add(k))).add(P(y.sub(h).sub(k))).div(h.mul(k).mul(4));
  return mix(near, clamp(far, 0, 1), step(0.5, h.add(k)));
}).setLayout(fnLayout('slPulseBox', 'float', { x: 'float', dx: 'float', dy: 'float', w: 'float' }));
