// stripes — the lecture's stripes: su = fract(uv.x * f); color1 (coverage 1) where su < w.
// Coverage of color1 in each anti-aliasing mode; x = uv.x·f is the continuous coordinate and
// (dx, dy) = dFdx(uv), dFdy(uv). 'box' is exact for the linearised footprint (1-D in u).
float stripes(vec2 uv, float f, float w) {
  return pulse(uv.x * f, w);
}
float stripesBlur(vec2 uv, float f, float w, float blur) {
  return pulseSmooth(uv.x * f, w, blur);
}
float stripesFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  return pulseSmooth(uv.x * f, w, fwidthEdge(dx.x * f, dy.x * f));
}
float stripesBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  return pulseBox(uv.x * f, dx.x * f, dy.x * f, w);
}
