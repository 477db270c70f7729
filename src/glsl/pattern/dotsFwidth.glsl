// slDotsFwidth — the dots with an edge one pixel wide ('fwidth'): the derivatives projected on the radius.
// uv: texture coordinates; f: periods per unit of uv; w: the disc's diameter (fraction of the cell).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: dotsFwidth in src/reference/pattern/dots.ts
#ifndef SL_FNC_DOTSFWIDTH
#define SL_FNC_DOTSFWIDTH
#include <sl_radialDirection>
#include <sl_discSmooth>
#include <sl_fwidthEdge>
float slDotsFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 q = fract(uv * f) - 0.5;
  vec2 n = slRadialDirection(q);
  return slDiscSmooth(length(q), 0.5 * w, slFwidthEdge(dot(n, dx) * f, dot(n, dy) * f));
}
#endif
