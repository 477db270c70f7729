// slPhongSpecular — Phong's highlight max(e·r, 0)^p with r = reflect(-l, n); zero where n·l <= 0, so a
// light behind the surface never makes a highlight.
// n: unit normal; l: unit vector to the light; e: unit vector to the eye; p: shininess >= 0.
// The base is kept above zero because pow(0, 0) is undefined in GLSL (we take 0^0 = 1).
// Twin: phongSpecular in src/reference/lighting/phongSpecular.ts
#ifndef SL_FNC_PHONGSPECULAR
#define SL_FNC_PHONGSPECULAR
float slPhongSpecular(vec3 n, vec3 l, vec3 e, float p) {
  vec3 r = reflect(-l, n);
  float lit = 1.0 - step(dot(n, l), 0.0);
  return lit * pow(max(dot(e, r), 1e-8), p);
}
#endif
