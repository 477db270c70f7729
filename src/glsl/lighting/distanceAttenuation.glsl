// slDistanceAttenuation — three.js's falloff for point and spot lights (getDistanceAttenuation):
// 1 / max(d^decay, 0.01), windowed smoothly to zero at the cut-off distance.
// d: distance to the light; invCutoff: 1/cut-off (0 for "no cut-off"), so that the window
// needs no division and no branch (with 0 it is exactly 1); decay: three's exponent.
// (d/cutoff)^4 by multiplication, not pow().
// Twin: distanceAttenuation in src/reference/lighting/distanceAttenuation.ts
#ifndef SL_FNC_DISTANCEATTENUATION
#define SL_FNC_DISTANCEATTENUATION
float slDistanceAttenuation(float d, float invCutoff, float decay) {
  float falloff = 1.0 / max(pow(d, decay), 0.01);
  float r = d * invCutoff;
  r *= r;
  float x = clamp(1.0 - r * r, 0.0, 1.0);
  return falloff * x * x;
}
#endif
