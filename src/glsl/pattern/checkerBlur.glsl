// slCheckerBlur — the checker with each axis's edges smoothed over a fixed width ('blur'), combined by slCheckerCombine.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// blur: half-width of each edge's smoothstep, in periods.
// w is not used (the same signature as the other patterns).
// Twin: checkerBlur in src/reference/pattern/checker.ts
#ifndef SL_FNC_CHECKERBLUR
#define SL_FNC_CHECKERBLUR
#include <sl_pulseSmooth>
#include <sl_checkerCombine>
float slCheckerBlur(vec2 uv, float f, float w, float blur) {
  vec2 x = uv * f * 0.5;
  return slCheckerCombine(slPulseSmooth(x.x, 0.5, 0.5 * blur), slPulseSmooth(x.y, 0.5, 0.5 * blur));
}
#endif
