// TSL sibling of src/glsl/aa/trapezoidCdf.glsl; twin: trapezoidCdf in src/reference/aa/trapezoidCdf.ts.
import { abs, Fn, max, min, sign } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';

/**
 * slTrapezoidCdf: fraction of a footprint u0 + U(-h, h) + U(-k, k) (h >= k) below offset d.
 * Ramp minus a corner term, so no small difference is divided by a small number.
 */
export const slTrapezoidCdf = /* @__PURE__ */ Fn(([d, h0, k]: [F, F, F]) => {
  const h = max(h0, 1e-7).toVar();
  const s = abs(d).toVar();
  const e = max(k.div(h.mul(2)), 1e-6).toVar();
  const z = s.sub(h).div(h.mul(2));
  const q = max(e.sub(abs(z)), 0).toVar();
  return sign(d).mul(min(s.div(h.mul(2)), 0.5).sub(q.mul(q).div(e.mul(4)))).add(0.5);
}).setLayout(fnLayout('slTrapezoidCdf', 'float', { d: 'float', h: 'float', k: 'float' }));
