// slDotsBox — the dots averaged over the pixel footprint ('box'): two closed forms, both computed
// (no per-pixel branch) and chosen by footprint size:
//  - tiny footprints (area < (r/32)², strong magnification): the footprint projected on the
//    radius, the edge treated as straight — exact up to the edge's curvature in the footprint;
//  - otherwise slDiscBox over the axis-aligned box with the footprint's per-axis RMS extent
//    (exact, up to slDiscBox's asin polynomial, for axis-aligned rectangular footprints; an
//    approximation for rotated or sheared ones). Converges to the mean π w²/4 under minification.
// uv: texture coordinates; f: periods per unit of uv; w: the disc's diameter (fraction of the cell).
// dx, dy: the screen derivatives of uv, dFdx(uv) and dFdy(uv).
// Twin: dotsBox in src/reference/pattern/dots.ts
#ifndef SL_FNC_DOTSBOX
#define SL_FNC_DOTSBOX
#include <sl_radialDirection>
#include <sl_trapezoidCdf>
#include <sl_discBox>
float slDotsBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  float r = 0.5 * w;
  vec2 p = uv * f;
  vec2 gx = dx * f, gy = dy * f;
  // Straight-edge closed form.
  vec2 q = fract(p) - 0.5;
  vec2 n = slRadialDirection(q);
  float a = abs(dot(n, gx)), b = abs(dot(n, gy));
  float edge = slTrapezoidCdf(r - length(q), 0.5 * max(a, b), 0.5 * min(a, b));
  // Box of the same per-axis variance as the parallelogram footprint, in the cell's local coordinates.
  vec2 hsz = 0.5 * sqrt(gx * gx + gy * gy);
  vec2 c = fract(p);
  float area = slDiscBox(c - hsz, c + hsz, r);
  float tiny = step(4.0 * hsz.x * hsz.y, r * r / 1024.0);
  return mix(area, edge, tiny);
}
#endif
