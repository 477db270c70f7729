// rings — concentric rings around uv (0.5, 0.5): ρ = f·|uv - (0.5, 0.5)|, color1 where
// fract(ρ) < w. ρ is the continuous coordinate; its screen derivatives come from uv's by the
// chain rule (f·n·duv, n the radial unit vector). 'box' filters the pulse train in ρ over the
// footprint projected on the radius: exact where the rings are straight across the footprint,
// an approximation near the centre, where they curve within one pixel.
float ringsCoord(vec2 uv, float f) {
  return f * length(uv - 0.5);
}
vec2 ringsRadial(vec2 uv) {
  vec2 q = uv - 0.5;
  float d = length(q);
  return mix(vec2(1.0, 0.0), q / max(d, 1e-12), step(1e-12, d));
}
float rings(vec2 uv, float f, float w) {
  return pulse(ringsCoord(uv, f), w);
}
float ringsBlur(vec2 uv, float f, float w, float blur) {
  return pulseSmooth(ringsCoord(uv, f), w, blur);
}
float ringsFwidth(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 n = ringsRadial(uv);
  return pulseSmooth(ringsCoord(uv, f), w, fwidthEdge(dot(n, dx) * f, dot(n, dy) * f));
}
float ringsBox(vec2 uv, vec2 dx, vec2 dy, float f, float w) {
  vec2 n = ringsRadial(uv);
  return pulseBox(ringsCoord(uv, f), dot(n, dx) * f, dot(n, dy) * f, w);
}
