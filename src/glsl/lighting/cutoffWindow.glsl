// slCutoffWindow — three.js's smooth window to zero at a light's cut-off distance: (1 − (d/cutoff)^4)²
// clamped, given r = d / cutoff (0 for "no cut-off", where it is exactly 1). By multiplication, not pow().
// Twin: cutoffWindow in src/reference/lighting/distanceAttenuation.ts
#ifndef SL_FNC_CUTOFFWINDOW
#define SL_FNC_CUTOFFWINDOW
float slCutoffWindow(float r) {
  r *= r;
  float x = clamp(1.0 - r * r, 0.0, 1.0);
  return x * x;
}
#endif
