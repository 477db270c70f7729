// slStripes — the lecture's stripes: su = fract(uv.x·f); coverage of color1 1 where su < w, else 0
// (the unfiltered point sample, 'none').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// Twin: stripes in src/reference/pattern/stripes.ts
#ifndef SL_FNC_STRIPES
#define SL_FNC_STRIPES
#include <sl_pulse>
float slStripes(vec2 uv, float f, float w) {
  return slPulse(uv.x * f, w);
}
#endif
