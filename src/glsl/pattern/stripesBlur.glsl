// slStripesBlur — the stripes' coverage with both edges smoothed over a fixed width ('blur').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// blur: half-width of each edge's smoothstep, in periods.
// Twin: stripesBlur in src/reference/pattern/stripes.ts
#ifndef SL_FNC_STRIPESBLUR
#define SL_FNC_STRIPESBLUR
#include <sl_pulseSmooth>
float slStripesBlur(vec2 uv, float f, float w, float blur) {
  return slPulseSmooth(uv.x * f, w, blur);
}
#endif
