// slRingsFwidth — the rings with edges one pixel wide ('fwidth'): ρ's derivatives by the chain rule.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: ringsFwidth in src/reference/pattern/rings.ts
#ifndef SL_FNC_RINGSFWIDTH
#define SL_FNC_RINGSFWIDTH
#include <sl_radialDirection>
#include <sl_pulseSmooth>
#include <sl_fwidthEdge>
#include <sl_ringsCoord>
float slRingsFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 n = slRadialDirection(uv - 0.5);
  return slPulseSmooth(slRingsCoord(uv, f), w, slFwidthEdge(dot(n, dx) * f, dot(n, dy) * f));
}
#endif
