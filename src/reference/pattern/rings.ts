import { fwidthEdge } from '../aa/fwidthEdge';
import { pulse } from '../aa/pulse';
import { pulseBox } from '../aa/pulseBox';
import { pulseSmooth } from '../aa/pulseSmooth';
import { dot2, length2, type Vec2 } from '../aa/vec2';
import { radialDirection } from './radialDirection';

/** Twins of slRingsCoord, slRings, slRingsBlur, slRingsFwidth, slRingsBox (src/glsl/pattern/rings*.glsl). */
export const ringsCoord = (uv: Vec2, f: number): number => f * length2([uv[0] - 0.5, uv[1] - 0.5]);
export const rings = (uv: Vec2, f: number, w: number): number => pulse(ringsCoord(uv, f), w);
export const ringsBlur = (uv: Vec2, f: number, w: number, blur: number): number => pulseSmooth(ringsCoord(uv, f), w, blur);
export function ringsFwidth(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const n = radialDirection([uv[0] - 0.5, uv[1] - 0.5]);
  return pulseSmooth(ringsCoord(uv, f), w, fwidthEdge(dot2(n, dx) * f, dot2(n, dy) * f));
}
export function ringsBox(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const n = radialDirection([uv[0] - 0.5, uv[1] - 0.5]);
  return pulseBox(ringsCoord(uv, f), dot2(n, dx) * f, dot2(n, dy) * f, w);
}
