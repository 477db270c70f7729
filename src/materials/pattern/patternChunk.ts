import { ANTIALIAS_MODES, PATTERN_NAMES } from '../../reference/pattern/names';

/** Every pattern and anti-aliasing mode: the one list (src/reference/pattern/names.ts) the schema, twins and shaders share. */
export const PATTERNS = PATTERN_NAMES;
export const MODES = ANTIALIAS_MODES;

/** The define that selects a pattern / a mode (one of each is set). */
export const patternDefine = (p: string): string => `SL_PATTERN_${p.toUpperCase()}`;
export const modeDefine = (m: string): string => `SL_AA_${m.toUpperCase()}`;

/** One of a pattern's four library functions (src/glsl/pattern): slStripes, slStripesBlur … */
interface Variant {
  /** The macro that names it for the selected pattern, with its parameters. */
  macro: string;
  /** The suffix of the function and chunk names: sl_stripes + 'Blur'. */
  suffix: string;
  /** The call's arguments: the macro's and the material's uniforms. */
  args: string;
}
export const POINT_VARIANT: Variant = { macro: 'SL_POINT(uv)', suffix: '', args: 'uv, slFrequency, slWidth' };
const FILTERED_VARIANTS: Variant[] = [
  POINT_VARIANT,
  { macro: 'SL_BLUR(uv)', suffix: 'Blur', args: 'uv, slFrequency, slWidth, slBlur' },
  { macro: 'SL_FWIDTH(uv, dx, dy)', suffix: 'Fwidth', args: 'uv, dx, dy, slFrequency, slWidth' },
  { macro: 'SL_BOX(uv, dx, dy)', suffix: 'Box', args: 'uv, dx, dy, slFrequency, slWidth' },
];

const glslName = (p: string, suffix: string): string => `sl${p[0].toUpperCase()}${p.slice(1)}${suffix}`;

/**
 * Every pattern's chunks for the given variants, and the `#if` chain, generated from
 * PATTERNS, that points the variants' macros at the selected pattern's functions. Every
 * pattern has the same signatures, so selecting one is only naming it: this composes,
 * it computes nothing of its own. The functions read the uniforms slFrequency and slWidth
 * (and slBlur), declared by the material before its main().
 */
export function patternSelection(variants: readonly Variant[]): string {
  const includes = PATTERNS.flatMap((p) => variants.map((v) => `#include <sl_${p}${v.suffix}>`));
  const chain = PATTERNS.map((p, i) =>
    [`#${i === 0 ? 'if' : 'elif'} defined(${patternDefine(p)})`, ...variants.map((v) => `#define ${v.macro} ${glslName(p, v.suffix)}(${v.args})`)].join('\n'),
  );
  return [...includes, ...chain, '#endif'].join('\n');
}

/**
 * The coverage of color1 at uv in the selected mode, dx/dy the screen derivatives of uv:
 * `slPatternCoverage(uv, dx, dy)`. Shared by PatternMaterial and the lab's error overlay;
 * the library's chunks must be registered (registerShadingLabChunks) or expanded.
 */
export const PATTERN_COVERAGE_GLSL = /* glsl */ `
uniform float slFrequency;
uniform float slWidth;
uniform float slBlur;
uniform int slSamples;
${/* @__PURE__ */ patternSelection(FILTERED_VARIANTS)}
#include <sl_supersampleOffset>

float slPatternCoverage(vec2 uv, vec2 dx, vec2 dy) {
#if defined(SL_AA_BLUR)
  return SL_BLUR(uv);
#elif defined(SL_AA_FWIDTH)
  return SL_FWIDTH(uv, dx, dy);
#elif defined(SL_AA_BOX)
  return SL_BOX(uv, dx, dy);
#elif defined(SL_AA_SUPERSAMPLE)
  // N×N point samples over the footprint; the loop bound is a uniform, not a per-pixel value.
  float sum = 0.0;
  for (int j = 0; j < 8; j++) {
    if (j >= slSamples) break;
    for (int i = 0; i < 8; i++) {
      if (i >= slSamples) break;
      sum += SL_POINT(uv + slSupersampleOffset(dx, dy, i, j, slSamples));
    }
  }
  return sum / float(slSamples * slSamples);
#else
  return SL_POINT(uv);
#endif
}
`;

/** PatternMaterial's surface: the filtered pattern colour, averaged in linear RGB (mix is linear). */
export const PATTERN_SURFACE_GLSL = /* glsl */ `
${PATTERN_COVERAGE_GLSL}
uniform vec3 slColor1;
uniform vec3 slColor2;
vec4 slSurfaceColor() {
  // Derivatives of the continuous coordinate, taken in uniform control flow.
  vec2 dx = dFdx(vSlUv);
  vec2 dy = dFdy(vSlUv);
  return vec4(mix(slColor2, slColor1, slPatternCoverage(vSlUv, dx, dy)), 1.0);
}
`;
