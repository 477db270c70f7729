// slGridFwidth — the grid with each axis's line edges one pixel wide ('fwidth').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: gridFwidth in src/reference/pattern/grid.ts
#ifndef SL_FNC_GRIDFWIDTH
#define SL_FNC_GRIDFWIDTH
#include <sl_pulseSmooth>
#include <sl_fwidthEdge>
#include <sl_gridCombine>
float slGridFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return slGridCombine(slPulseSmooth(x.x, w, slFwidthEdge(dx.x * f, dy.x * f)), slPulseSmooth(x.y, w, slFwidthEdge(dx.y * f, dy.y * f)));
}
#endif
