// slLambert — Lambertian diffuse reflectance max(n·l, 0): light from behind adds nothing.
// n: unit normal; l: unit vector to the light, in the same space.
// Twin: lambert in src/reference/lighting/lambert.ts
#ifndef SL_FNC_LAMBERT
#define SL_FNC_LAMBERT
float slLambert(vec3 n, vec3 l) {
  return max(dot(n, l), 0.0);
}
#endif
