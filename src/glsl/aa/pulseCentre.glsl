// slPulseCentre — offset of x from the centre of its pulse (duty w), in [-0.5, 0.5): the pulse is |c| < w/2.
// Twin: pulseCentre in src/reference/aa/pulse.ts
#ifndef SL_FNC_PULSECENTRE
#define SL_FNC_PULSECENTRE
float slPulseCentre(float x, float w) {
  return fract(x - 0.5 * w + 0.5) - 0.5;
}
#endif
