// slGridBox — the grid averaged over the pixel footprint ('box'), each axis alone: exact for
// axis-aligned footprints in uv, the separable approximation otherwise.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: gridBox in src/reference/pattern/grid.ts
#ifndef SL_FNC_GRIDBOX
#define SL_FNC_GRIDBOX
#include <sl_pulseBox>
#include <sl_gridCombine>
float slGridBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return slGridCombine(slPulseBox(x.x, dx.x * f, dy.x * f, w), slPulseBox(x.y, dx.y * f, dy.y * f, w));
}
#endif
