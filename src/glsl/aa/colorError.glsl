// slColorError — per-pixel error between two linear RGB colours a and b: the root mean square over the
// three channels (what the benchmark's RMSE averages, and what the lab's heatmap shows).
// Twin: colorError in src/reference/aa/colorError.ts
#ifndef SL_FNC_COLORERROR
#define SL_FNC_COLORERROR
float slColorError(vec3 a, vec3 b) {
  vec3 d = a - b;
  return sqrt(dot(d, d) / 3.0);
}
#endif
