import { fwidthEdge } from '../aa/fwidthEdge';
import { pulse } from '../aa/pulse';
import { pulseBoxHalfWidth } from '../aa/pulseBoxHalfWidth';
import { pulseSmooth } from '../aa/pulseSmooth';
import type { Vec2 } from '../aa/vec2';

/** Twins of slCheckerCombine, slChecker, slCheckerBlur, slCheckerFwidth, slCheckerBox (src/glsl/pattern/checker*.glsl; w is not used). */
export const checkerCombine = (a: number, b: number): number => a * b + (1 - a) * (1 - b);
export const checker = (uv: Vec2, f: number, _w: number): number => checkerCombine(pulse(uv[0] * f * 0.5, 0.5), pulse(uv[1] * f * 0.5, 0.5));
export const checkerBlur = (uv: Vec2, f: number, _w: number, blur: number): number =>
  checkerCombine(pulseSmooth(uv[0] * f * 0.5, 0.5, 0.5 * blur), pulseSmooth(uv[1] * f * 0.5, 0.5, 0.5 * blur));
export function checkerFwidth(uv: Vec2, dx: Vec2, dy: Vec2, f: number, _w: number): number {
  const s = f * 0.5;
  return checkerCombine(pulseSmooth(uv[0] * s, 0.5, fwidthEdge(dx[0] * s, dy[0] * s)), pulseSmooth(uv[1] * s, 0.5, fwidthEdge(dx[1] * s, dy[1] * s)));
}
/** 4 slices along the footprint's longer side, each separable (see checkerBox.glsl). */
export function checkerBox(uv: Vec2, dx: Vec2, dy: Vec2, f: number, _w: number): number {
  const s = f * 0.5;
  const gx: Vec2 = [dx[0] * s, dx[1] * s];
  const gy: Vec2 = [dy[0] * s, dy[1] * s];
  const longY = gy[0] * gy[0] + gy[1] * gy[1] >= gx[0] * gx[0] + gx[1] * gx[1];
  const along: Vec2 = longY ? [gy[0] * 0.25, gy[1] * 0.25] : [gx[0] * 0.25, gx[1] * 0.25];
  const across = longY ? gx : gy;
  const hx = Math.max(0.5 * Math.hypot(across[0], along[0]), 1e-4);
  const hy = Math.max(0.5 * Math.hypot(across[1], along[1]), 1e-4);
  let sum = 0;
  for (let k = 0; k < 4; k++) {
    const c: Vec2 = [uv[0] * s + along[0] * (k - 1.5), uv[1] * s + along[1] * (k - 1.5)];
    sum += checkerCombine(pulseBoxHalfWidth(c[0], hx, 0.5), pulseBoxHalfWidth(c[1], hy, 0.5));
  }
  return 0.25 * sum;
}
