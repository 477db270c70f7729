// TSL siblings of src/glsl/aa/asinPositive.glsl, discSegment.glsl, discQuadrant.glsl and discBox.glsl;
// twins in src/reference/aa/discBox.ts.
import { abs, clamp, float, floor, Fn, max, min, mix, sign, sqrt, step, vec2 } from 'three/tsl';
import { fnLayout, type F, type V2 } from './fnLayout';

const PI = 3.14159265358979;

/** slAsinPositive: asin(z) for z in [0, 1] (Abramowitz & Stegun 4.4.46, 8 terms: |error| <= 2e-8 rad). */
export const slAsinPositive = /* @__PURE__ */ Fn(([z]: [F]) => {
  const coefficients = [0.0066700901, -0.0170881256, 0.030891881, -0.0501743046, 0.0889789874, -0.2145988016, 1.570796305];
  let p: F = float(-0.0012624911);
  for (const c of coefficients) p = p.mul(z).add(c); // Horner, as the GLSL writes it out
  return float(1.5707963268).sub(sqrt(max(float(1).sub(z), 0)).mul(p));
}).setLayout(fnLayout('slAsinPositive', 'float', { z: 'float' }));

/** slDiscSegment: ∫0^X sqrt(r² - t²) dt (X >= 0), the area of a strip of the half disc. */
export const slDiscSegment = /* @__PURE__ */ Fn(([X0, r]: [F, F]) => {
  const X = min(X0, r).toVar();
  return X.mul(sqrt(max(r.mul(r).sub(X.mul(X)), 0))).add(r.mul(r).mul(slAsinPositive(X.div(r)))).mul(0.5);
}).setLayout(fnLayout('slDiscSegment', 'float', { X: 'float', r: 'float' }));

/** slDiscQuadrant: signed area of disc ∩ [0,X]×[0,Y]; sx, sy are slDiscSegment of |X|, |Y|. */
export const slDiscQuadrant = /* @__PURE__ */ Fn(([X, Y, sx, sy, r]: [F, F, F, F, F]) => {
  const ax = min(abs(X), r).toVar();
  const ay = min(abs(Y), r).toVar();
  const inside = step(ax.mul(ax).add(ay.mul(ay)), r.mul(r));
  return sign(X).mul(sign(Y)).mul(mix(sx.add(sy).sub(r.mul(r).mul(0.25 * PI)), ax.mul(ay), inside));
}).setLayout(fnLayout('slDiscQuadrant', 'float', { X: 'float', Y: 'float', sx: 'float', sy: 'float', r: 'float' }));

/**
 * slDiscBox: the average of a lattice of discs (radius r, one per unit cell) over the box
 * [p0, p1], in closed form: separable parts as products of differences, corners as a
 * four-term difference (see the GLSL file).
 */
export const slDiscBox = /* @__PURE__ */ Fn(([p0, p1, r0]: [V2, V2, F]) => {
  const r = max(r0, 1e-6).toVar();
  const n0 = floor(p0).toVar(), n1 = floor(p1).toVar();
  const q0 = p0.sub(n0).sub(0.5).toVar(), q1 = p1.sub(n1).sub(0.5).toVar();
  const M = r.mul(r).mul(PI).toVar();
  const G = (q: F) => sign(q).mul(slDiscSegment(abs(q), r));
  const gx0 = G(q0.x).toVar(), gx1 = G(q1.x).toVar(), gy0 = G(q0.y).toVar(), gy1 = G(q1.y).toVar();
  const dnx = n1.x.sub(n0.x).toVar(), dny = n1.y.sub(n0.y).toVar();
  const sep = M.mul(dnx).mul(dny).add(dnx.mul(2).mul(gy1.sub(gy0))).add(dny.mul(2).mul(gx1.sub(gx0)));
  const Q = (x: F, y: F, gx: F, gy: F) => slDiscQuadrant(x, y, abs(gx), abs(gy), r);
  const g = Q(q1.x, q1.y, gx1, gy1).sub(Q(q0.x, q1.y, gx0, gy1)).sub(Q(q1.x, q0.y, gx1, gy0)).add(Q(q0.x, q0.y, gx0, gy0));
  const size = max(p1.sub(p0), vec2(1e-12)).toVar();
  return clamp(sep.add(g).div(size.x.mul(size.y)), 0, 1);
}).setLayout(fnLayout('slDiscBox', 'float', { p0: 'vec2', p1: 'vec2', r: 'float' }));
