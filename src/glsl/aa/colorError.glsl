// colorError — per-pixel error between two linear RGB colours: the root mean square over the
// three channels (what the benchmark's RMSE averages, and what the lab's heatmap shows).
float colorError(vec3 a, vec3 b) {
  vec3 d = a - b;
  return sqrt(dot(d, d) / 3.0);
}
