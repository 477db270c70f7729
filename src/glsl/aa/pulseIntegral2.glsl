// slPulseIntegral2 — the second antiderivative of the pulse train of duty w (1 on [n, n+w)). Integrating
// slPulseIntegral1 once more:
//   P2(x) = w·n(n-1)/2 + n(w - w²/2) + n·w·f + min(f, w)²/2 + w·max(f - w, 0),  n = floor(x), f = fract(x)
// A second difference of P2 is the exact average of the pulse over a trapezoidal footprint.
// Twin: pulseIntegral2 in src/reference/aa/pulseIntegral.ts
#ifndef SL_FNC_PULSEINTEGRAL2
#define SL_FNC_PULSEINTEGRAL2
float slPulseIntegral2(float x, float w) {
  float n = floor(x);
  float f = x - n;
  float m = min(f, w);
  return w * n * (n - 1.0) * 0.5 + n * (w - 0.5 * w * w) + n * w * f + 0.5 * m * m + w * max(f - w, 0.0);
}
#endif
