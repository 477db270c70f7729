// slStripesFwidth — the stripes' coverage with edges one pixel wide, from the derivatives ('fwidth').
// x = uv.x·f is the continuous coordinate; its derivatives are dx.x·f, dy.x·f.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: stripesFwidth in src/reference/pattern/stripes.ts
#ifndef SL_FNC_STRIPESFWIDTH
#define SL_FNC_STRIPESFWIDTH
#include <sl_pulseSmooth>
#include <sl_fwidthEdge>
float slStripesFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  return slPulseSmooth(uv.x * f, w, slFwidthEdge(dx.x * f, dy.x * f));
}
#endif
