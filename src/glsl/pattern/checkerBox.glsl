// slCheckerBox — the checker averaged over the pixel footprint ('box'). The XNOR of two exact 1-D
// averages is exact only when the footprint's u and v extents are independent (an axis-aligned
// rectangle in uv). A sheared footprint (perspective makes them) couples u and v, and the
// checker, unlike the grid, is very sensitive to that; so the footprint is cut into 4 slices
// along its longer side, each averaged separably, per axis over the slice's RMS extent
// (slPulseBoxHalfWidth; the coupling within a slice is 4× smaller). Exact for axis-aligned
// footprints (then every slice is a rectangle); an approximation for sheared ones.
// uv: texture coordinates; f: periods per unit of uv; w: the width (fraction of a period).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// w is not used (the same signature as the other patterns).
// Twin: checkerBox in src/reference/pattern/checker.ts
#ifndef SL_FNC_CHECKERBOX
#define SL_FNC_CHECKERBOX
#include <sl_pulseBoxHalfWidth>
#include <sl_checkerCombine>
float slCheckerBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f * 0.5;
  vec2 gx = dx * f * 0.5, gy = dy * f * 0.5;
  float longY = step(dot(gx, gx), dot(gy, gy));
  vec2 along = mix(gx, gy, longY) * 0.25;
  vec2 across = mix(gy, gx, longY);
  // Every slice has the same RMS half-width per axis, so it is computed once.
  vec2 h = max(0.5 * sqrt(across * across + along * along), vec2(1e-4));
  float sum = 0.0;
  for (int k = 0; k < 4; k++) {
    vec2 c = x + along * (float(k) - 1.5);
    sum += slCheckerCombine(slPulseBoxHalfWidth(c.x, h.x, 0.5), slPulseBoxHalfWidth(c.y, h.y, 0.5));
  }
  return 0.25 * sum;
}
#endif
