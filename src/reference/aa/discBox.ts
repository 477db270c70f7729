import { clamp, mixScalar, step } from '../vec3';
import { sign, type Vec2 } from './vec2';

/** Twin of slAsinPositive (src/glsl/aa/asinPositive.glsl): asin(z) on [0, 1] by Abramowitz & Stegun 4.4.46 (|error| <= 2e-8). */
export function asinPositive(z: number): number {
  const c = [1.570796305, -0.2145988016, 0.0889789874, -0.0501743046, 0.030891881, -0.0170881256, 0.0066700901, -0.0012624911];
  let p = 0;
  for (let i = c.length - 1; i >= 0; i--) p = p * z + c[i];
  return 1.5707963268 - Math.sqrt(Math.max(1 - z, 0)) * p;
}

/** Twin of slDiscSegment (src/glsl/aa/discSegment.glsl): area of the part of a disc of radius r centred at 0 with 0 <= x <= X (X >= 0). */
export function discSegment(X: number, r: number): number {
  X = Math.min(X, r);
  return 0.5 * (X * Math.sqrt(Math.max(r * r - X * X, 0)) + r * r * asinPositive(X / r));
}

/** Twin of slDiscQuadrant (src/glsl/aa/discQuadrant.glsl): signed area of disc ∩ [0,X]×[0,Y]. */
export function discQuadrant(X: number, Y: number, sx: number, sy: number, r: number): number {
  const ax = Math.min(Math.abs(X), r);
  const ay = Math.min(Math.abs(Y), r);
  const inside = step(ax * ax + ay * ay, r * r);
  return sign(X) * sign(Y) * mixScalar(sx + sy - 0.25 * Math.PI * r * r, ax * ay, inside);
}

/** Twin of slDiscBox (src/glsl/aa/discBox.glsl): average of the disc lattice (radius r, centred in unit cells) over the box [p0, p1]. */
export function discBox(p0: Vec2, p1: Vec2, r: number): number {
  r = Math.max(r, 1e-6);
  const n0 = [Math.floor(p0[0]), Math.floor(p0[1])];
  const n1 = [Math.floor(p1[0]), Math.floor(p1[1])];
  const q0 = [p0[0] - n0[0] - 0.5, p0[1] - n0[1] - 0.5];
  const q1 = [p1[0] - n1[0] - 0.5, p1[1] - n1[1] - 0.5];
  const M = Math.PI * r * r;
  const G = (q: number) => sign(q) * discSegment(Math.abs(q), r);
  const gx0 = G(q0[0]), gx1 = G(q1[0]), gy0 = G(q0[1]), gy1 = G(q1[1]);
  const dnx = n1[0] - n0[0], dny = n1[1] - n0[1];
  const sep = M * dnx * dny + dnx * 2 * (gy1 - gy0) + dny * 2 * (gx1 - gx0);
  const g =
    discQuadrant(q1[0], q1[1], Math.abs(gx1), Math.abs(gy1), r) -
    discQuadrant(q0[0], q1[1], Math.abs(gx0), Math.abs(gy1), r) -
    discQuadrant(q1[0], q0[1], Math.abs(gx1), Math.abs(gy0), r) +
    discQuadrant(q0[0], q0[1], Math.abs(gx0), Math.abs(gy0), r);
  const sx = Math.max(p1[0] - p0[0], 1e-12), sy = Math.max(p1[1] - p0[1], 1e-12);
  return clamp((sep + g) / (sx * sy), 0, 1);
}
