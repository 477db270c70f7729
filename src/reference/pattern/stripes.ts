import { fwidthEdge } from '../aa/fwidthEdge';
import { pulse } from '../aa/pulse';
import { pulseBox } from '../aa/pulseBox';
import { pulseSmooth } from '../aa/pulseSmooth';
import type { Vec2 } from '../aa/vec2';

/** Twins of slStripes, slStripesBlur, slStripesFwidth, slStripesBox (src/glsl/pattern/stripes*.glsl). */
export const stripes = (uv: Vec2, f: number, w: number): number => pulse(uv[0] * f, w);
export const stripesBlur = (uv: Vec2, f: number, w: number, blur: number): number => pulseSmooth(uv[0] * f, w, blur);
export const stripesFwidth = (uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number =>
  pulseSmooth(uv[0] * f, w, fwidthEdge(dx[0] * f, dy[0] * f));
export const stripesBox = (uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number): number => pulseBox(uv[0] * f, dx[0] * f, dy[0] * f, w);
