// TSL sibling of src/glsl/aa/supersampleOffset.glsl; twin: supersampleOffset in src/reference/aa/supersample.ts.
import { float, Fn, vec2 } from 'three/tsl';
import { fnLayout, type I, type V2 } from './fnLayout';

/** slSupersampleOffset: sample (i, j) of an n×n grid over the pixel square, mapped by the derivatives (dx, dy). */
export const slSupersampleOffset = /* @__PURE__ */ Fn(([dx, dy, i, j, n]: [V2, V2, I, I, I]) => {
  const s = vec2(float(i), float(j)).add(0.5).div(float(n)).sub(0.5).toVar();
  return dx.mul(s.x).add(dy.mul(s.y));
}).setLayout(fnLayout('slSupersampleOffset', 'vec2', { dx: 'vec2', dy: 'vec2', i: 'int', j: 'int', n: 'int' }));
