// pulseBoxRms — the pulse train (duty w) averaged over a 1-D box whose width matches the RMS
// extent of the pixel footprint, sqrt(dx² + dy²): the issue's closed form, a difference of
// P1(x) = floor(x)·w + min(fract(x), w). Equals pulseBox when one derivative is zero, and is
// a few times cheaper; used where a pattern needs many 1-D averages (checker's slices).
// The width is kept >= 1e-4 periods so the difference is not divided by ~0.
float pulseIntegral1(float x, float w) {
  return floor(x) * w + min(fract(x), w);
}

// The average over [x - h, x + h] (h >= 1e-4), for callers that reuse one width.
float pulseBoxHalfWidth(float x, float h, float w) {
  float y = fract(x); // a local coordinate keeps P1's values small
  return (pulseIntegral1(y + h, w) - pulseIntegral1(y - h, w)) / (2.0 * h);
}

float pulseBoxRms(float x, float dx, float dy, float w) {
  return pulseBoxHalfWidth(x, max(0.5 * sqrt(dx * dx + dy * dy), 1e-4), w);
}
