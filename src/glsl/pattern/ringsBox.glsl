// slRingsBox — the rings averaged over the pixel footprint ('box'): the pulse train in ρ over the
// footprint projected on the radius. Exact where the rings are straight across the footprint,
// an approximation near the centre, where they curve within one pixel.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: ringsBox in src/reference/pattern/rings.ts
#ifndef SL_FNC_RINGSBOX
#define SL_FNC_RINGSBOX
#include <sl_radialDirection>
#include <sl_pulseBox>
#include <sl_ringsCoord>
float slRingsBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 n = slRadialDirection(uv - 0.5);
  return slPulseBox(slRingsCoord(uv, f), dot(n, dx) * f, dot(n, dy) * f, w);
}
#endif
