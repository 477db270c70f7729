// slRingsBlur — the rings with both edges smoothed over a fixed width ('blur').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// blur: half-width of each edge's smoothstep, in periods.
// Twin: ringsBlur in src/reference/pattern/rings.ts
#ifndef SL_FNC_RINGSBLUR
#define SL_FNC_RINGSBLUR
#include <sl_pulseSmooth>
#include <sl_ringsCoord>
float slRingsBlur(vec2 uv, float f, float w, float blur) {
  return slPulseSmooth(slRingsCoord(uv, f), w, blur);
}
#endif
