import { fwidthEdge } from '../aa/fwidthEdge';
import { pulse } from '../aa/pulse';
import { pulseBox } from '../aa/pulseBox';
import { pulseSmooth } from '../aa/pulseSmooth';
import type { Vec2 } from '../aa/vec2';

/** Twins of slGridCombine, slGrid, slGridBlur, slGridFwidth, slGridBox (src/glsl/pattern/grid*.glsl). */
export const gridCombine = (a: number, b: number): number => 1 - (1 - a) * (1 - b);
export const grid = (uv: Vec2, f: number, w: number): number => gridCombine(pulse(uv[0] * f + 0.5 * w, w), pulse(uv[1] * f + 0.5 * w, w));
export const gridBlur = (uv: Vec2, f: number, w: number, blur: number): number =>
  gridCombine(pulseSmooth(uv[0] * f + 0.5 * w, w, blur), pulseSmooth(uv[1] * f + 0.5 * w, w, blur));
export const gridFwidth = (uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number =>
  gridCombine(
    pulseSmooth(uv[0] * f + 0.5 * w, w, fwidthEdge(dx[0] * f, dy[0] * f)),
    pulseSmooth(uv[1] * f + 0.5 * w, w, fwidthEdge(dx[1] * f, dy[1] * f)),
  );
export const gridBox = (uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number =>
  gridCombine(pulseBox(uv[0] * f + 0.5 * w, dx[0] * f, dy[0] * f, w), pulseBox(uv[1] * f + 0.5 * w, dx[1] * f, dy[1] * f, w));
