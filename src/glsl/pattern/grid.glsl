// grid — lines of width w (a fraction of the period, so in uv units: they keep their
// perspective thickness) centred on every integer of u·f and of v·f; color1 on the lines.
// Coverage = 1 - (1-a)(1-b) of the two 1-D line coverages; 'box' filters each axis alone:
// exact for axis-aligned footprints in uv, the separable approximation otherwise.
float gridCombine(float a, float b) {
  return 1.0 - (1.0 - a) * (1.0 - b);
}
float grid(vec2 uv, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return gridCombine(pulse(x.x, w), pulse(x.y, w));
}
float gridBlur(vec2 uv, float f, float w, float blur) {
  vec2 x = uv * f + 0.5 * w;
  return gridCombine(pulseSmooth(x.x, w, blur), pulseSmooth(x.y, w, blur));
}
float gridFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return gridCombine(pulseSmooth(x.x, w, fwidthEdge(dx.x * f, dy.x * f)), pulseSmooth(x.y, w, fwidthEdge(dx.y * f, dy.y * f)));
}
float gridBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 x = uv * f + 0.5 * w;
  return gridCombine(pulseBox(x.x, dx.x * f, dy.x * f, w), pulseBox(x.y, dx.y * f, dy.y * f, w));
}
