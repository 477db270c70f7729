// slDistanceAttenuation — three.js's falloff for point and spot lights (getDistanceAttenuation):
// 1 / max(d^decay, 0.01), windowed smoothly to zero at the cut-off distance (slCutoffWindow).
// d: distance to the light; invCutoff: 1/cut-off (0 for "no cut-off"), so that the window
// needs no division and no branch (with 0 it is exactly 1); decay: three's exponent.
// Twin: distanceAttenuation in src/reference/lighting/distanceAttenuation.ts
#ifndef SL_FNC_DISTANCEATTENUATION
#define SL_FNC_DISTANCEATTENUATION
#include <sl_cutoffWindow>
float slDistanceAttenuation(float d, float invCutoff, float decay) {
  return slCutoffWindow(d * invCutoff) / max(pow(d, decay), 0.01);
}
#endif
