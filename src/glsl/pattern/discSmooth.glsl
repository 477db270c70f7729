// slDiscSmooth — coverage of a disc of radius r at distance d from its centre, both edges of the
// radial profile smoothed over [-e, e] (so w = 0 stays 0).
// Twin: discSmooth in src/reference/pattern/dots.ts
#ifndef SL_FNC_DISCSMOOTH
#define SL_FNC_DISCSMOOTH
float slDiscSmooth(float d, float r, float e) {
  e = max(e, 1e-6);
  return smoothstep(-e, e, r - d) - smoothstep(-e, e, -r - d);
}
#endif
