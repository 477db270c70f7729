import { supersampleOffset } from '../aa/supersample';
import type { Vec2 } from '../aa/vec2';
import { mix, type Vec3 } from '../vec3';
import { checker, checkerBlur, checkerBox, checkerFwidth } from './checker';
import { dots, dotsBlur, dotsBox, dotsFwidth } from './dots';
import { grid, gridBlur, gridBox, gridFwidth } from './grid';
import { rings, ringsBlur, ringsBox, ringsFwidth } from './rings';
import { stripes, stripesBlur, stripesBox, stripesFwidth } from './stripes';

import type { AntialiasMode, PatternName } from './names';

export { PATTERN_NAMES, ANTIALIAS_MODES, type PatternName, type AntialiasMode } from './names';

type Point = (uv: Vec2, f: number, w: number) => number;
type Blur = (uv: Vec2, f: number, w: number, blur: number) => number;
type Filtered = (uv: Vec2, dx: Vec2, dy: Vec2, f: number, w: number) => number;
const FAMILIES: Record<PatternName, { point: Point; blur: Blur; fwidth: Filtered; box: Filtered }> = {
  stripes: { point: stripes, blur: stripesBlur, fwidth: stripesFwidth, box: stripesBox },
  checker: { point: checker, blur: checkerBlur, fwidth: checkerFwidth, box: checkerBox },
  grid: { point: grid, blur: gridBlur, fwidth: gridFwidth, box: gridBox },
  dots: { point: dots, blur: dotsBlur, fwidth: dotsFwidth, box: dotsBox },
  rings: { point: rings, blur: ringsBlur, fwidth: ringsFwidth, box: ringsBox },
};

export interface PatternParams {
  pattern: PatternName;
  antialias: AntialiasMode;
  frequency: number;
  width: number;
  blur: number;
  samples: number;
}

/**
 * Twin of the material's dispatch, slPatternCoverage (src/materials/pattern/patternChunk.ts,
 * not a library file): the coverage of color1 at uv, with dx, dy the screen derivatives of uv (the GPU's dFdx/dFdy).
 */
export function patternCoverage(p: PatternParams, uv: Vec2, dx: Vec2, dy: Vec2): number {
  const fam = FAMILIES[p.pattern];
  switch (p.antialias) {
    case 'none':
      return fam.point(uv, p.frequency, p.width);
    case 'blur':
      return fam.blur(uv, p.frequency, p.width, p.blur);
    case 'fwidth':
      return fam.fwidth(uv, dx, dy, p.frequency, p.width);
    case 'box':
      return fam.box(uv, dx, dy, p.frequency, p.width);
    case 'supersample': {
      let sum = 0;
      for (let j = 0; j < p.samples; j++) {
        for (let i = 0; i < p.samples; i++) {
          const o = supersampleOffset(dx, dy, i, j, p.samples);
          sum += fam.point([uv[0] + o[0], uv[1] + o[1]], p.frequency, p.width);
        }
      }
      return sum / (p.samples * p.samples);
    }
  }
}

/** The point-sampled coverage (the 'none' mode) of a pattern. */
export const patternPoint = (pattern: PatternName, uv: Vec2, f: number, w: number): number => FAMILIES[pattern].point(uv, f, w);

/** Linear colour for a coverage of color1: mix(color2, color1, coverage), as the shader does. */
export const patternColor = (color1: Vec3, color2: Vec3, coverage: number): Vec3 => mix(color2, color1, coverage);

/**
 * The pattern's mean coverage of color1 over a period — what 'box' converges to under
 * strong minification. Rings: the mean over an area many rings wide.
 */
export function patternMean(pattern: PatternName, w: number): number {
  switch (pattern) {
    case 'stripes':
    case 'rings':
      return w;
    case 'checker':
      return 0.5;
    case 'grid':
      return 1 - (1 - w) * (1 - w);
    case 'dots':
      return (Math.PI * w * w) / 4;
  }
}
