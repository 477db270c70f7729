// slGridBlur — the grid with each axis's line edges smoothed over a fixed width ('blur').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// blur: half-width of each edge's smoothstep, in periods.
// Twin: gridBlur in src/reference/pattern/grid.ts
#ifndef SL_FNC_GRIDBLUR
#define SL_FNC_GRIDBLUR
#include <sl_pulseSmooth>
#include <sl_gridCombine>
float slGridBlur(vec2 uv, float f, float w, float blur) {
  vec2 x = uv * f + 0.5 * w;
  return slGridCombine(slPulseSmooth(x.x, w, blur), slPulseSmooth(x.y, w, blur));
}
#endif
