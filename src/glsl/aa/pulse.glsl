// slPulse — the lecture's stripe test as a coverage function of the continuous coordinate x:
// 1 where fract(x) < w (color1), else 0. The unfiltered point sample ('none').
// Twin: pulse in src/reference/aa/pulse.ts
#ifndef SL_FNC_PULSE
#define SL_FNC_PULSE
float slPulse(float x, float w) {
  return 1.0 - step(w, fract(x));
}
#endif
