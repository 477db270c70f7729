// One texel of a baked pattern: the pattern's coverage of color1 averaged over the texel's
// square of uv, mixed in linear RGB and stored as three stores sRGB bytes.
//
// Where the maths lives, and why it is called from here: that average is the pattern's 'box'
// filter, defined once as GLSL (src/glsl/pattern/*Box.glsl) with its TypeScript twin
// (src/reference/pattern). A CPU baker must evaluate it on the CPU; a third copy of the box
// integrals here would be the same maths written twice more and free to drift, so the baker
// evaluates the twins' box functions (pure functions of their arguments) and owns only the
// runtime around them: the square footprint, the colour mix, the encoding, the levels
// (bakePattern.ts). What keeps this honest is the test: test/unit/texture.bake.test.ts and
// test/browser/texture.baked.test.ts judge the baked texels against an independent integral
// (the lecture's point-sampled pattern written out in the test, supersampled over each texel).
import { Color, SRGBColorSpace, type RGB } from 'three';
import type { Vec2 } from '../reference/aa/vec2';
import { checkerBox } from '../reference/pattern/checker';
import { dotsBox } from '../reference/pattern/dots';
import { gridBox } from '../reference/pattern/grid';
import type { PatternName } from '../reference/pattern/names';
import { ringsBox } from '../reference/pattern/rings';
import { stripesBox } from '../reference/pattern/stripes';

type BoxAverage = (uv: Vec2, dx: Vec2, dy: Vec2, frequency: number, width: number) => number;
const BOX: Record<PatternName, BoxAverage> = { stripes: stripesBox, checker: checkerBox, grid: gridBox, dots: dotsBox, rings: ringsBox };

export interface BakeColors {
  pattern: PatternName;
  frequency: number;
  width: number;
  /** Working-space (linear) colours, as three's Color holds them. */
  color1: Color;
  color2: Color;
}

const _mixed = new Color();
const _srgb: RGB = { r: 0, g: 0, b: 0 };
const byte = (x: number): number => Math.round(Math.min(Math.max(x, 0), 1) * 255);

/** Texel (i, j) of an n × n level (row j at v = (j + ½)/n), written as sRGB RGBA8 at `out[k…k+3]`. */
export function writePatternTexel(p: BakeColors, n: number, i: number, j: number, out: Uint8Array, k: number): void {
  const ts = 1 / n;
  const coverage = BOX[p.pattern]([(i + 0.5) * ts, (j + 0.5) * ts], [ts, 0], [0, ts], p.frequency, p.width);
  _mixed.copy(p.color2).lerp(p.color1, coverage).getRGB(_srgb, SRGBColorSpace);
  out[k] = byte(_srgb.r);
  out[k + 1] = byte(_srgb.g);
  out[k + 2] = byte(_srgb.b);
  out[k + 3] = 255;
}
