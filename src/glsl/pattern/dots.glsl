// dots — a disc of diameter w (a fraction of the cell) centred in each cell of uv·f; color1 inside.
// discSmooth: both edges of the disc's radial profile smoothed over [-e, e] (so w = 0 stays 0).
// 'box': two closed forms, both computed (no per-pixel branch) and chosen by footprint size:
//  - tiny footprints (area < (r/32)², strong magnification): the footprint projected on the
//    radius, the edge treated as straight — exact up to the edge's curvature in the footprint;
//  - otherwise discBox over the axis-aligned box with the footprint's per-axis RMS extent
//    (exact, up to discBox's asin polynomial, for axis-aligned rectangular footprints; an
//    approximation for rotated or sheared ones). Converges to the mean π w²/4 under minification.
float dots(vec2 uv, float f, float w) {
  return 1.0 - step(0.5 * w, length(fract(uv * f) - 0.5));
}
float discSmooth(float d, float r, float e) {
  e = max(e, 1e-6);
  return smoothstep(-e, e, r - d) - smoothstep(-e, e, -r - d);
}
float dotsBlur(vec2 uv, float f, float w, float blur) {
  return discSmooth(length(fract(uv * f) - 0.5), 0.5 * w, blur);
}
// Unit vector from the cell's centre (any unit vector at the centre itself).
vec2 dotsRadial(vec2 q) {
  float d = length(q);
  return mix(vec2(1.0, 0.0), q / max(d, 1e-12), step(1e-12, d));
}
float dotsFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 q = fract(uv * f) - 0.5;
  vec2 n = dotsRadial(q);
  return discSmooth(length(q), 0.5 * w, fwidthEdge(dot(n, dx) * f, dot(n, dy) * f));
}
float dotsBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  float r = 0.5 * w;
  vec2 p = uv * f;
  vec2 gx = dx * f, gy = dy * f;
  // Straight-edge closed form.
  vec2 q = fract(p) - 0.5;
  vec2 n = dotsRadial(q);
  float a = abs(dot(n, gx)), b = abs(dot(n, gy));
  float edge = trapezoidCdf(r - length(q), 0.5 * max(a, b), 0.5 * min(a, b));
  // Box of the same per-axis variance as the parallelogram footprint, in the cell's local coordinates.
  vec2 hsz = 0.5 * sqrt(gx * gx + gy * gy);
  vec2 c = fract(p);
  float area = discBox(c - hsz, c + hsz, r);
  float tiny = step(4.0 * hsz.x * hsz.y, r * r / 1024.0);
  return mix(area, edge, tiny);
}
