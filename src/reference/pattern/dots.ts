import { discBox } from '../aa/discBox';
import { fwidthEdge } from '../aa/fwidthEdge';
import { trapezoidCdf } from '../aa/trapezoidCdf';
import { dot2, length2, type Vec2 } from '../aa/vec2';
import { fract, mixScalar, smoothstep, step } from '../vec3';
import { radialDirection } from './radialDirection';

/** Twins of slDots, slDiscSmooth, slDotsBlur, slDotsFwidth, slDotsBox (src/glsl/pattern/dots*.glsl, discSmooth.glsl). */
const cellOffset = (uv: Vec2, f: number): Vec2 => [fract(uv[0] * f) - 0.5, fract(uv[1] * f) - 0.5];

export const dots = (uv: Vec2, f: number, w: number): number => 1 - step(0.5 * w, length2(cellOffset(uv, f)));

export function discSmooth(d: number, r: number, e: number): number {
  e = Math.max(e, 1e-6);
  return smoothstep(-e, e, r - d) - smoothstep(-e, e, -r - d);
}

export const dotsBlur = (uv: Vec2, f: number, w: number, blur: number): number => discSmooth(length2(cellOffset(uv, f)), 0.5 * w, blur);

export function dotsFwidth(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const q = cellOffset(uv, f);
  const n = radialDirection(q);
  return discSmooth(length2(q), 0.5 * w, fwidthEdge(dot2(n, dx) * f, dot2(n, dy) * f));
}

export function dotsBox(uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number {
  const r = 0.5 * w;
  const gx: Vec2 = [dx[0] * f, dx[1] * f];
  const gy: Vec2 = [dy[0] * f, dy[1] * f];
  const q = cellOffset(uv, f);
  const n = radialDirection(q);
  const a = Math.abs(dot2(n, gx)), b = Math.abs(dot2(n, gy));
  const edge = trapezoidCdf(r - length2(q), 0.5 * Math.max(a, b), 0.5 * Math.min(a, b));
  const hx = 0.5 * Math.sqrt(gx[0] * gx[0] + gy[0] * gy[0]);
  const hy = 0.5 * Math.sqrt(gx[1] * gx[1] + gy[1] * gy[1]);
  const c: Vec2 = [fract(uv[0] * f), fract(uv[1] * f)];
  const area = discBox([c[0] - hx, c[1] - hy], [c[0] + hx, c[1] + hy], r);
  const tiny = step(4 * hx * hy, (r * r) / 1024);
  return mixScalar(area, edge, tiny);
}
