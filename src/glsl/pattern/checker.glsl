// checker — color1 where floor(u·f) + floor(v·f) is even (w is not used). Per axis, "floor(x)
// is even" is the pulse of duty ½ in x/2, so the checker is the XNOR a·b + (1-a)(1-b) of two
// 1-D coverages. 'blur' and 'fwidth' filter each axis alone and combine the same way.
// 'box': the XNOR of two exact 1-D averages is exact only when the footprint's u and v extents
// are independent (an axis-aligned rectangle in uv). A sheared footprint (perspective makes
// them) couples u and v, and the checker, unlike the grid, is very sensitive to that; so the
// footprint is cut into 4 slices along its longer side, each averaged separably and
// per axis by pulseBoxRms (the coupling within a slice is 4× smaller). Exact for axis-aligned
// footprints (then every slice is a rectangle); an approximation for sheared ones.
float checkerCombine(float a, float b) {
  return a * b + (1.0 - a) * (1.0 - b);
}
float checker(vec2 uv, float f, float w) {
  vec2 x = uv * f * 0.5;
  return checkerCombine(pulse(x.x, 0.5), pulse(x.y, 0.5));
}
float checkerBlur(vec2 uv, float f, float w, float blur) {
  vec2 x = uv * f * 0.5;
  return checkerCombine(pulseSmooth(x.x, 0.5, 0.5 * blur), pulseSmooth(x.y, 0.5, 0.5 * blur));
}
float checkerFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f * 0.5;
  vec2 gx = dx * f * 0.5, gy = dy * f * 0.5;
  return checkerCombine(pulseSmooth(x.x, 0.5, fwidthEdge(gx.x, gy.x)), pulseSmooth(x.y, 0.5, fwidthEdge(gx.y, gy.y)));
}
float checkerBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f * 0.5;
  vec2 gx = dx * f * 0.5, gy = dy * f * 0.5;
  float longY = step(dot(gx, gx), dot(gy, gy));
  vec2 along = mix(gx, gy, longY) * 0.25;
  vec2 across = mix(gy, gx, longY);
  // Every slice has the same RMS half-width per axis (pulseBoxRms's), so it is computed once.
  vec2 h = max(0.5 * sqrt(across * across + along * along), vec2(1e-4));
  float sum = 0.0;
  for (int k = 0; k < 4; k++) {
    vec2 c = x + along * (float(k) - 1.5);
    sum += checkerCombine(pulseBoxHalfWidth(c.x, h.x, 0.5), pulseBoxHalfWidth(c.y, h.y, 0.5));
  }
  return 0.25 * sum;
}
