// slPulseBoxHalfWidth — the pulse train (duty w) averaged over the 1-D box [x - h, x + h], h >= 1e-4 periods
// (so the difference is not divided by ~0): a difference of slPulseIntegral1 in a local
// coordinate, which keeps P1's values small. Cheaper than slPulseBox; for callers that need many
// 1-D averages of one width (the checker's slices, with the footprint's RMS extent as h).
// Twin: pulseBoxHalfWidth in src/reference/aa/pulseBoxHalfWidth.ts
#ifndef SL_FNC_PULSEBOXHALFWIDTH
#define SL_FNC_PULSEBOXHALFWIDTH
#include <sl_pulseIntegral1>
float slPulseBoxHalfWidth(float x, float h, float w) {
  float y = fract(x);
  return (slPulseIntegral1(y + h, w) - slPulseIntegral1(y - h, w)) / (2.0 * h);
}
#endif
