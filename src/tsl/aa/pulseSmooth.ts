// TSL sibling of src/glsl/aa/pulseSmooth.glsl; twin: pulseSmooth in src/reference/aa/pulseSmooth.ts.
import { Fn, max, smoothstep } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';
import { slPulseCentre } from './pulse';

/**
 * slPulseSmooth: the pulse train of duty w with both edges of each period smoothed over
 * [-e, e] (the pulse and its two neighbours), so the profile is symmetric. Valid for e <= 0.5.
 */
export const slPulseSmooth = /* @__PURE__ */ Fn(([x, w, e0]: [F, F, F]) => {
  const e = max(e0, 1e-6).toVar(); // smoothstep(a, a, x) is undefined
  const c = slPulseCentre(x, w).toVar();
  const hw = w.mul(0.5).toVar();
  const s = (d: F) => smoothstep(e.negate(), e, d);
  const up = c.add(hw), down = c.sub(hw);
  return s(up.add(1)).sub(s(down.add(1))).add(s(up)).sub(s(down)).add(s(up.sub(1))).sub(s(down.sub(1)));
}).setLayout(fnLayout('slPulseSmooth', 'float', { x: 'float', w: 'float', e: 'float' }));
