// TSL sibling of src/glsl/aa/fwidthEdge.glsl; twin: fwidthEdge in src/reference/aa/fwidthEdge.ts.
import { abs, Fn, min } from 'three/tsl';
import { fnLayout, type F } from './fnLayout';

/** slFwidthEdge: half-width of a one-pixel transition, 0.5·(|dx| + |dy|), capped at half a period. */
export const slFwidthEdge = /* @__PURE__ */ Fn(([dx, dy]: [F, F]) => min(abs(dx).add(abs(dy)).mul(0.5), 0.5)).setLayout(
  fnLayout('slFwidthEdge', 'float', { dx: 'float', dy: 'float' }),
);
