// slChecker — color1 where floor(u·f) + floor(v·f) is even (the unfiltered point sample, 'none').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// w is not used (the same signature as the other patterns).
// Twin: checker in src/reference/pattern/checker.ts
#ifndef SL_FNC_CHECKER
#define SL_FNC_CHECKER
#include <sl_pulse>
#include <sl_checkerCombine>
float slChecker(vec2 uv, float f, float w) {
  vec2 x = uv * f * 0.5;
  return slCheckerCombine(slPulse(x.x, 0.5), slPulse(x.y, 0.5));
}
#endif
