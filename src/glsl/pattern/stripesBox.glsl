// slStripesBox — the exact average of the stripes over the pixel footprint ('box'): exact for the
// linearised footprint (the stripes vary in u only).
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: stripesBox in src/reference/pattern/stripes.ts
#ifndef SL_FNC_STRIPESBOX
#define SL_FNC_STRIPESBOX
#include <sl_pulseBox>
float slStripesBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  return slPulseBox(uv.x * f, dx.x * f, dy.x * f, w);
}
#endif
