// slAsinPositive — asin(z) for z in [0, 1] (Abramowitz & Stegun 4.4.46, |error| <= 2e-8 rad, below float32's
// own): several times cheaper than asin() on software rasterisers. The 8-term form matters: the
// 4-term one (5e-5) is fine for asin itself but its slope error shows in slDiscBox's differences.
// Twin: asinPositive in src/reference/aa/discBox.ts
#ifndef SL_FNC_ASINPOSITIVE
#define SL_FNC_ASINPOSITIVE
float slAsinPositive(float z) {
  float p = -0.0012624911;
  p = p * z + 0.0066700901;
  p = p * z - 0.0170881256;
  p = p * z + 0.0308918810;
  p = p * z - 0.0501743046;
  p = p * z + 0.0889789874;
  p = p * z - 0.2145988016;
  p = p * z + 1.5707963050;
  return 1.5707963268 - sqrt(max(1.0 - z, 0.0)) * p;
}
#endif
