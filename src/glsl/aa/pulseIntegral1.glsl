// slPulseIntegral1 — the first antiderivative of the pulse train of duty w (1 on [n, n+w)):
// P1(x) = floor(x)·w + min(fract(x), w). A difference of P1 is the exact average of the pulse
// over a 1-D box.
// Twin: pulseIntegral1 in src/reference/aa/pulseIntegral.ts
#ifndef SL_FNC_PULSEINTEGRAL1
#define SL_FNC_PULSEINTEGRAL1
float slPulseIntegral1(float x, float w) {
  return floor(x) * w + min(fract(x), w);
}
#endif
