// slDotsBlur — the dots with their edge smoothed over a fixed width ('blur').
// uv: texture coordinates; f: periods per unit of uv; w: the disc's diameter (fraction of the cell).
// blur: half-width of the edge's smoothstep, in cells.
// Twin: dotsBlur in src/reference/pattern/dots.ts
#ifndef SL_FNC_DOTSBLUR
#define SL_FNC_DOTSBLUR
#include <sl_discSmooth>
float slDotsBlur(vec2 uv, float f, float w, float blur) {
  return slDiscSmooth(length(fract(uv * f) - 0.5), 0.5 * w, blur);
}
#endif
