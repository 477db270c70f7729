// slCheckerCombine — the checker from the 1-D coverages a, b of its two axes: their XNOR a·b + (1-a)(1-b)
// (per axis, "floor(x) is even" is the pulse of duty ½ in x/2).
// Twin: checkerCombine in src/reference/pattern/checker.ts
#ifndef SL_FNC_CHECKERCOMBINE
#define SL_FNC_CHECKERCOMBINE
float slCheckerCombine(float a, float b) {
  return a * b + (1.0 - a) * (1.0 - b);
}
#endif
