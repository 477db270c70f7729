// slTrapezoidCdf — fraction of a pixel footprint lying below offset d, when the footprint's coordinate is
// u0 + U(-h, h) + U(-k, k) (a pixel square mapped linearly: its two screen derivatives give the
// two uniform terms; h >= k). That distribution is a trapezoid; its CDF is the clamped ramp
// 0.5 + d/(2h) with its corners rounded over [h-k, h+k]. Written as ramp minus a corner term so
// that no small difference is divided by a small number: stable for any h and k (k -> 0 gives
// the box, h -> 0 the step).
// Twin: trapezoidCdf in src/reference/aa/trapezoidCdf.ts
#ifndef SL_FNC_TRAPEZOIDCDF
#define SL_FNC_TRAPEZOIDCDF
float slTrapezoidCdf(float d, float h, float k) {
  h = max(h, 1e-7);
  float s = abs(d);
  float e = max(k / (2.0 * h), 1e-6);
  float z = (s - h) / (2.0 * h);
  float q = max(e - abs(z), 0.0);
  return 0.5 + sign(d) * (min(s / (2.0 * h), 0.5) - q * q / (4.0 * e));
}
#endif
