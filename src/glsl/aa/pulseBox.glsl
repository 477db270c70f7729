// slPulseBox — the exact average of the pulse train (duty w) over the pixel footprint, whose
// coordinate spans x + dx·U(-½,½) + dy·U(-½,½) (dx, dy: its screen derivatives). That is the
// pulse integrated against a trapezoid, in closed form, two ways, both exact:
//  - footprint under one period (h + k <= 0.5): the sum of the trapezoid CDF over the four
//    edges that can reach it (this pulse's two, and the nearer edge of each neighbour; the
//    farther ones are wholly on one side) — stable however strong the magnification;
//  - larger: a second difference of slPulseIntegral2 in a local coordinate — stable because
//    the footprint is large. Converges to the mean w under strong minification.
// k is kept >= 1% of h (changes the average by < 0.1%) so the second difference stays well conditioned.
// Twin: pulseBox in src/reference/aa/pulseBox.ts
#ifndef SL_FNC_PULSEBOX
#define SL_FNC_PULSEBOX
#include <sl_pulseCentre>
#include <sl_trapezoidCdf>
#include <sl_pulseIntegral2>
float slPulseBox(float x, float dx, float dy, float w) {
  float h = max(0.5 * max(abs(dx), abs(dy)), 1e-7);
  float k = max(0.5 * min(abs(dx), abs(dy)), 0.01 * h);
  float c = slPulseCentre(x, w);
  float hw = 0.5 * w;
  // 1 - T(d) = T(-d): the left neighbour's falling edge is written as a CDF of -d.
  float near = slTrapezoidCdf(c + hw, h, k) - slTrapezoidCdf(c - hw, h, k)
             + slTrapezoidCdf(-(c - hw + 1.0), h, k) + slTrapezoidCdf(c + hw - 1.0, h, k);
  float y = fract(x);
  float far = (slPulseIntegral2(y + h + k, w) - slPulseIntegral2(y + h - k, w)
             - slPulseIntegral2(y - h + k, w) + slPulseIntegral2(y - h - k, w)) / (4.0 * h * k);
  return mix(near, clamp(far, 0.0, 1.0), step(0.5, h + k));
}
#endif
