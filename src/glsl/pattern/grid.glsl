// slGrid — lines of width w (a fraction of the period, so in uv units: they keep their
// perspective thickness) centred on every integer of u·f and of v·f; color1 on the lines.
// The unfiltered point sample ('none').
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// Twin: grid in src/reference/pattern/grid.ts
#ifndef SL_FNC_GRID
#define SL_FNC_GRID
#include <sl_pulse>
#include <sl_gridCombine>
float slGrid(vec2 uv, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return slGridCombine(slPulse(x.x, w), slPulse(x.y, w));
}
#endif
