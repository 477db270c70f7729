import { fwidthEdge } from '../aa/fwidthEdge';
import { pulse } from '../aa/pulse';
import { pulseBox } from '../aa/pulseBox';
import { pulseSmooth } from '../aa/pulseSmooth';
import { dot2, length2, type Vec2 } from '../aa/vec2';

/** Twins of src/glsl/pattern/rings.glsl. */
export const ringsCoord = (uv: Vec2, f: number): number => f * length2([uv[0] - 0.5, uv[1] - 0.5]);
export function ringsRadial(uv: Vec2): Vec2 {
  const q: Vec2 = [uv[0] - 0.5, uv[1] - 0.5];
  const d = length2(q);
  return d >= 1e-12 ? [q[0] / d, q[1] / d] : [1, 0];
}
export const rings = (uv: Vec2, f: number, w: number): number => pulse(ringsCoord(uv, f), w);
export const ringsBlur = (uv: Vec2, f: number, w: number, blur: number): number => pulseSmooth(ringsCoord(uv, f), w, blur);
export function ringsFwidth(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const n = ringsRadial(uv);
  return pulseSmooth(ringsCoord(uv, f), w, fwidthEdge(dot2(n, dx) * f, dot2(n, dy) * f));
}
export function ringsBox(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const n = ringsRadial(uv);
  return pulseBox(ringsCoord(uv, f), dot2(n, dx) * f, dot2(n, dy) * f, w);
}
