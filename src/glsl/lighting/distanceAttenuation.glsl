// distanceAttenuation — three.js's falloff for point and spot lights (getDistanceAttenuation):
// 1 / max(d^decay, 0.01), windowed smoothly to zero at `cutoff` when cutoff > 0.
// (d/cutoff)^4 by multiplication: pow() is exp2(log2()) and costs far more per pixel.
float distanceAttenuation(float d, float cutoff, float decay) {
  float falloff = 1.0 / max(pow(d, decay), 0.01);
  float r = d / max(cutoff, 1e-20);
  r *= r;
  float x = clamp(1.0 - r * r, 0.0, 1.0);
  return falloff * (cutoff > 0.0 ? x * x : 1.0);
}
