// distanceAttenuation — three.js's falloff for point and spot lights (getDistanceAttenuation):
// 1 / max(d^decay, 0.01), windowed smoothly to zero at the cut-off distance.
// Takes 1/cutoff (0 for "no cut-off") so that the window needs no division and no branch:
// with invCutoff = 0 the window is exactly 1. (d/cutoff)^4 by multiplication, not pow().
float distanceAttenuation(float d, float invCutoff, float decay) {
  float falloff = 1.0 / max(pow(d, decay), 0.01);
  float r = d * invCutoff;
  r *= r;
  float x = clamp(1.0 - r * r, 0.0, 1.0);
  return falloff * x * x;
}
