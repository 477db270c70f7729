// slPulseSmooth — the pulse train of duty w in x with BOTH edges of each period smoothed by smoothstep
// over [-e, e] (e in periods). The lecture's smoothstep(sw - blur, sw + blur, su) only softens
// the 0→1 edge ("this is one sided!"); here each period's rising edge (-w/2) and falling edge
// (+w/2) are smoothed alike, for the pulse and its two neighbours, so the profile is symmetric
// and w = 0 / w = 1 stay exactly 0 / 1. Valid for e <= 0.5.
// Twin: pulseSmooth in src/reference/aa/pulseSmooth.ts
#ifndef SL_FNC_PULSESMOOTH
#define SL_FNC_PULSESMOOTH
#include <sl_pulseCentre>
float slPulseSmooth(float x, float w, float e) {
  e = max(e, 1e-6); // smoothstep(a, a, x) is undefined in GLSL
  float c = slPulseCentre(x, w);
  float hw = 0.5 * w;
  return smoothstep(-e, e, c + hw + 1.0) - smoothstep(-e, e, c - hw + 1.0)
       + smoothstep(-e, e, c + hw) - smoothstep(-e, e, c - hw)
       + smoothstep(-e, e, c + hw - 1.0) - smoothstep(-e, e, c - hw - 1.0);
}
#endif
