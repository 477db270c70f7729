import { PATTERN_GLSL } from './patternGlsl';

export const PATTERNS = ['stripes', 'checker', 'grid', 'dots', 'rings'] as const;
export const MODES = ['none', 'blur', 'fwidth', 'box', 'supersample'] as const;

/** The define that selects a pattern / a mode (one of each is set). */
export const patternDefine = (p: string): string => `SL_PATTERN_${p.toUpperCase()}`;
export const modeDefine = (m: string): string => `SL_AA_${m.toUpperCase()}`;

// Every pattern has the same four signatures (src/glsl/pattern/*.glsl), so selecting one is
// only naming it: the chunk composes, it computes nothing of its own.
const select = PATTERNS.map(
  (p, i) => `#${i === 0 ? 'if' : 'elif'} defined(${patternDefine(p)})
#define SL_POINT(uv) ${p}(uv, slFrequency, slWidth)
#define SL_BLUR(uv) ${p}Blur(uv, slFrequency, slWidth, slBlur)
#define SL_FWIDTH(uv, dx, dy) ${p}Fwidth(uv, dx, dy, slFrequency, slWidth)
#define SL_BOX(uv, dx, dy) ${p}Box(uv, dx, dy, slFrequency, slWidth)`,
).join('\n');

/**
 * The coverage of color1 at uv in the selected mode, dx/dy the screen derivatives of uv.
 * Shared by PatternMaterial and the lab's error overlay.
 */
export const PATTERN_COVERAGE_GLSL = /* glsl */ `
${PATTERN_GLSL}
uniform float slFrequency;
uniform float slWidth;
uniform float slBlur;
uniform int slSamples;
${select}
#endif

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
      sum += SL_POINT(uv + supersampleOffset(dx, dy, i, j, slSamples));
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
